using System;
using Newtonsoft.Json;

namespace MaterialConverter.Model.Options
{
    /// <summary>Reads and writes an <see cref="OctaneVersion"/> as its name ("2024.1"); any other value is an error naming the allowed ones.</summary>
    internal sealed class OctaneVersionJsonConverter : JsonConverter<OctaneVersion>
    {
        public override void WriteJson(JsonWriter writer, OctaneVersion? value, JsonSerializer serializer)
        {
            if (value == null) writer.WriteNull();
            else writer.WriteValue(value.Name);
        }

        public override OctaneVersion? ReadJson(JsonReader reader, Type objectType, OctaneVersion? existingValue, bool hasExistingValue, JsonSerializer serializer)
        {
            if (reader.TokenType == JsonToken.Null) return null;
            // A number is refused too: 2020.10 and 2020.1 would be the same double.
            var text = reader.TokenType == JsonToken.String ? (string?)reader.Value : null;
            if (text != null && OctaneVersion.TryParse(text, out var version)) return version;
            throw new JsonSerializationException("OctaneVersion '" + (text ?? Convert.ToString(reader.Value, System.Globalization.CultureInfo.InvariantCulture) ?? reader.TokenType.ToString())
                + "' is not one of " + OctaneVersion.Names
                + " (write it as a string, e.g. \"2024.1\").");
        }
    }
}
