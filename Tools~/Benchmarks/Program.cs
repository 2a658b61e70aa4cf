using System;
using System.Globalization;
using BenchmarkDotNet.Running;

namespace MaterialConverter.Benchmarks
{
    public static class Program
    {
        /// <summary>
        /// BenchmarkDotNet suites, or <c>library DIR MATERIALS TEXTURES FILES</c> (writes a <see cref="SyntheticLibrary"/>)
        /// and <c>scale DIR</c> (<see cref="ScaleBenchmark"/>: matconv over generated libraries, time and peak memory).
        /// </summary>
        public static int Main(string[] args)
        {
            if (args.Length == 5 && args[0] == "library")
            {
                SyntheticLibrary.Write(args[1], Int(args[2]), Int(args[3]), Int(args[4]));
                Console.WriteLine(args[1]);
                return 0;
            }
            if (args.Length >= 2 && args[0] == "scale") return ScaleBenchmark.Run(args[1], args.AsSpan(2).ToArray());
            BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args);
            return 0;
        }

        private static int Int(string text) => int.Parse(text, NumberStyles.None, CultureInfo.InvariantCulture);
    }
}
