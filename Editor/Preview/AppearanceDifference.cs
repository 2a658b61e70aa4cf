using System;
using System.Buffers;

namespace MaterialConverter.Preview
{
    /// <summary>
    /// How different two swatches look: the CIEDE2000 difference of every pixel where both show the sphere (the backdrop
    /// is the same in both and would only dilute the figure), summarised by its mean and 95th percentile. The mean says
    /// how far the whole material moved; the 95th percentile catches a highlight or a map that changed in one region.
    /// </summary>
    public sealed class AppearanceDifference
    {
        private AppearanceDifference(double mean, double p95, double max, int pixels)
        {
            Mean = mean;
            P95 = p95;
            Max = max;
            Pixels = pixels;
        }

        public double Mean { get; }
        public double P95 { get; }
        public double Max { get; }
        /// <summary>How many pixels were compared.</summary>
        public int Pixels { get; }

        /// <summary>A difference measured earlier, from its figures (a preview cache).</summary>
        public static AppearanceDifference FromFigures(double mean, double p95, double max, int pixels) => new AppearanceDifference(mean, p95, max, pixels);

        /// <summary>Compares two swatches of the same size; the colours are taken as displayed (linear clamped to 0..1).</summary>
        public static AppearanceDifference Compare(Swatch a, Swatch b)
        {
            if (a.Width != b.Width || a.Height != b.Height)
                throw new ArgumentException("Swatches of different sizes cannot be compared (" + a.Width + "x" + a.Height + " and " + b.Width + "x" + b.Height + ").");
            // One buffer per comparison for the percentile, and a run compares thousands: it comes from a pool.
            var differences = ArrayPool<double>.Shared.Rent(a.Coverage.Length);
            try
            {
                var count = 0;
                double sum = 0, max = 0;
                for (var i = 0; i < a.Coverage.Length; i++)
                {
                    if (!a.Coverage[i] || !b.Coverage[i]) continue;
                    var labA = CieLab.FromLinearRgb(a.Linear[i * 3], a.Linear[i * 3 + 1], a.Linear[i * 3 + 2]);
                    var labB = CieLab.FromLinearRgb(b.Linear[i * 3], b.Linear[i * 3 + 1], b.Linear[i * 3 + 2]);
                    var d = Ciede2000.Difference(labA, labB);
                    differences[count++] = d;
                    sum += d;
                    if (d > max) max = d;
                }
                if (count == 0) return new AppearanceDifference(0, 0, 0, 0);
                var rank = Math.Max(0, (int)Math.Ceiling(0.95 * count) - 1);
                return new AppearanceDifference(sum / count, Select(differences, count, rank), max, count);
            }
            finally
            {
                ArrayPool<double>.Shared.Return(differences);
            }
        }

        /// <summary>The value that would sit at <paramref name="rank"/> if the first <paramref name="count"/> values were sorted (Hoare's selection: linear time, where a sort was a third of the comparison's cost).</summary>
        private static double Select(double[] values, int count, int rank)
        {
            int left = 0, right = count - 1;
            while (left < right)
            {
                var pivot = MedianOfThree(values[left], values[left + (right - left) / 2], values[right]);
                int i = left, j = right;
                while (i <= j)
                {
                    while (values[i] < pivot) i++;
                    while (values[j] > pivot) j--;
                    if (i > j) break;
                    var swap = values[i];
                    values[i] = values[j];
                    values[j] = swap;
                    i++;
                    j--;
                }
                if (rank <= j) right = j;
                else if (rank >= i) left = i;
                else return values[rank];
            }
            return values[rank];
        }

        private static double MedianOfThree(double a, double b, double c)
            => a < b ? (b < c ? b : a < c ? c : a) : (a < c ? a : b < c ? c : b);
    }
}
