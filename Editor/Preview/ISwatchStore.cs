namespace MaterialConverter.Preview
{
    /// <summary>
    /// Where a host puts swatches once they are drawn (<see cref="Swatch.DropPixels"/>): a report's swatch folder, a
    /// cache. Called from whichever thread drew the swatch, so an implementation must be thread-safe.
    /// </summary>
    public interface ISwatchStore
    {
        /// <summary>Stores <paramref name="png"/> and returns the name pages refer to it by (relative to the report).</summary>
        string Store(byte[] png);
    }
}
