using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Reflection;
using MaterialConverter.Octane.Catalogue;
using MaterialConverter.Octane.Graph;
using NUnit.Framework;
using Newtonsoft.Json.Linq;

namespace MaterialConverter.Tests.Octane
{
    /// <summary>
    /// The catalogue is generated from octane-nodes.json by Tools~/generate-catalogue.py; these tests read the JSON
    /// again and compare every field, so a stale or hand-edited OctaneNodeCatalogue.Data.cs, or a generator bug,
    /// fails here rather than as a wrong pin in an exported material.
    /// </summary>
    [TestFixture]
    public class OctaneNodeCatalogueTests
    {
        /// <summary>The node types the converter can emit (the list the generator writes, in the same order).</summary>
        private static readonly int[] s_RequiredTypes =
        {
            130, 277, 16, 17, 18, 120, 19, 159,
            33, 31, 6, 9, 11, 57, 84,
            34, 35, 36, 131,
            39, 38, 106, 108, 46, 41, 51, 171, 174, 50, 107, 334,
            67, 66, 27, 465, 78,
            80, 97,
            54, 53,
            58,
            163,
            30005, 30007,
        };

        private const int RequiredTypeCount = 44;

        private static readonly Dictionary<string, OctaneValueKind> s_ValueKinds = new Dictionary<string, OctaneValueKind>
        {
            { "float", OctaneValueKind.Float },
            { "rgb", OctaneValueKind.Rgb },
            { "float2", OctaneValueKind.Float2 },
            { "float3", OctaneValueKind.Float3 },
            { "int", OctaneValueKind.Int },
            { "int2", OctaneValueKind.Int2 },
            { "int3", OctaneValueKind.Int3 },
            { "bool", OctaneValueKind.Bool },
            { "enum", OctaneValueKind.Enum },
            { "string", OctaneValueKind.String },
            { "link", OctaneValueKind.Link },
        };

        private static JObject? s_Json;
        private static JObject? s_Versions;

        /// <summary>Tools~/octane-versions.json: the minimum versions of node types, attributes and enum values.</summary>
        private static JObject Versions
            => s_Versions ??= JObject.Parse(File.ReadAllText(Path.Combine(TestPaths.PackageRoot, "Tools~", "octane-versions.json")));

        private static JObject Json
        {
            get
            {
                if (s_Json == null)
                {
                    var path = Path.Combine(SharedData.Reference, "octane-nodes.json");
                    s_Json = JObject.Parse(File.ReadAllText(path));
                }
                return s_Json;
            }
        }

        [Test]
        public void TheRequiredListHasOneEntryPerNodeTypeTheConverterEmits()
        {
            Assert.That(s_RequiredTypes, Has.Length.EqualTo(RequiredTypeCount));
            Assert.That(s_RequiredTypes, Is.Unique);
        }

        [Test]
        public void GivenARequiredNodeType_WhenLookedUp_ThenTheCatalogueHasIt([ValueSource(nameof(s_RequiredTypes))] int type)
        {
            var definition = OctaneNodeCatalogue.Find(type);

            Assert.That(definition, Is.Not.Null, "node type " + type);
            Assert.That(definition!.Type, Is.EqualTo(type));
            Assert.That(OctaneNodeCatalogue.Contains(type), Is.True);
        }

        [Test]
        public void TheCatalogueHoldsExactlyTheRequiredNodeTypes()
        {
            var types = OctaneNodeCatalogue.All.Select(definition => definition.Type).ToList();

            Assert.That(types, Is.EquivalentTo(s_RequiredTypes));
        }

        [Test]
        public void GivenACatalogueEntry_WhenComparedWithTheJson_ThenEveryPinAndAttributeMatches(
            [ValueSource(nameof(s_RequiredTypes))] int type)
        {
            var definition = OctaneNodeCatalogue.Find(type);
            Assert.That(definition, Is.Not.Null, "node type " + type);
            var mismatches = new List<string>();

            Compare(definition!, mismatches);

            Assert.That(mismatches, Is.Empty, string.Join(Environment.NewLine, mismatches));
        }

        [Test]
        public void WhenEveryCatalogueEntryIsCompared_ThenTheNumberOfEntriesAndPinsCheckedMatchesTheJson()
        {
            var mismatches = new List<string>();
            var entries = 0;
            var pins = 0;
            var attributes = 0;

            foreach (var definition in OctaneNodeCatalogue.All)
            {
                Compare(definition, mismatches);
                entries++;
                pins += definition.Pins.Count;
                attributes += definition.Attributes.Count;
            }

            Assert.That(mismatches, Is.Empty, string.Join(Environment.NewLine, mismatches));
            Assert.That(entries, Is.EqualTo(s_RequiredTypes.Length));
            var jsonNodes = s_RequiredTypes.Select(FindJsonNode).ToList();
            Assert.That(pins, Is.EqualTo(jsonNodes.Sum(node => ArrayOf(node, "pins").Count)).And.GreaterThan(0));
            Assert.That(attributes, Is.EqualTo(jsonNodes.Sum(node => ArrayOf(node, "attributes").Count)).And.GreaterThan(0));
        }

        [Test]
        public void EveryOctaneNodeTypesConstantNamesACatalogueEntry()
        {
            var constants = typeof(OctaneNodeTypes)
                .GetFields(BindingFlags.Public | BindingFlags.Static)
                .Where(field => field.IsLiteral && field.FieldType == typeof(int))
                .ToList();

            foreach (var constant in constants)
            {
                var type = (int)constant.GetValue(null)!;
                Assert.That(OctaneNodeCatalogue.Contains(type), Is.True, "OctaneNodeTypes." + constant.Name + " = " + type);
            }
            Assert.That(constants.Select(constant => (int)constant.GetValue(null)!), Is.EquivalentTo(s_RequiredTypes));
        }

        [Test]
        public void GivenAWellKnownTypeAndPinName_WhenLookedUp_ThenTheAccessorsReturnTheDefinition()
        {
            var roughness = OctaneNodeCatalogue.FindPin(OctaneNodeTypes.Universal, "roughness");

            Assert.That(OctaneNodeCatalogue.Get(OctaneNodeTypes.Universal).TypeName, Is.EqualTo("NT_MAT_UNIVERSAL"));
            Assert.That(roughness, Is.Not.Null);
            Assert.That(roughness!.DefaultText, Is.EqualTo("0.0632"));
            Assert.That(OctaneNodeCatalogue.FindAttribute(OctaneNodeTypes.RgbImage, "filename")!.Type, Is.EqualTo(OctaneAttributeType.FileName));
            Assert.That(OctaneNodeCatalogue.FindPin(OctaneNodeTypes.Universal, "noSuchPin"), Is.Null);
            Assert.That(OctaneNodeCatalogue.FindPin(12345, "roughness"), Is.Null);
        }

        [Test]
        public void GivenATypeOutsideTheCatalogue_WhenGotten_ThenItThrowsKeyNotFound()
        {
            Assert.That(OctaneNodeCatalogue.Contains(12345), Is.False);
            Assert.That(() => OctaneNodeCatalogue.Get(12345), Throws.TypeOf<KeyNotFoundException>());
        }

        [Test]
        public void GivenADeprecatedPin_WhenRead_ThenItIsKeptWithItsEndVersion()
        {
            var btdf = OctaneNodeCatalogue.FindPin(OctaneNodeTypes.Universal, "btdf");

            Assert.That(btdf, Is.Not.Null);
            Assert.That(btdf!.IsDeprecated, Is.True);
            Assert.That(btdf.EndVersion, Is.EqualTo(6000006));
        }

        // ---------------------------------------------------------------------------------------------------------
        // Comparison

        private static void Compare(OctaneNodeDefinition definition, List<string> mismatches)
        {
            var where = "node " + definition.Type;
            var node = FindJsonNode(definition.Type);
            var versionEntry = Versions["nodes"]?[definition.Type.ToString(CultureInfo.InvariantCulture)];
            if (versionEntry == null) mismatches.Add(where + ": octane-versions.json gives no minimum version");
            else Check(mismatches, where + " minVersion", (int?)versionEntry["minVersion"], definition.MinVersion);
            Check(mismatches, where + " name", (string?)node["name"], definition.Name);
            Check(mismatches, where + " typeName", (string?)node["typeName"], definition.TypeName);
            var outputs = ArrayOf(node, "outputs");
            if (outputs.Count == 0) mismatches.Add(where + ": the JSON has no output");
            else Check(mismatches, where + " output", PinTypeOf((string?)outputs[0]["pinType"]), definition.Output);

            var pins = ArrayOf(node, "pins");
            var expectedPinNames = pins.Select(pin => (string?)pin["name"]).ToList();
            var actualPinNames = definition.Pins.Select(pin => pin.Name).ToList();
            if (!expectedPinNames.SequenceEqual(actualPinNames))
                mismatches.Add(where + " pins: expected [" + string.Join(", ", expectedPinNames) + "] but was [" + string.Join(", ", actualPinNames) + "]");
            else
                for (var i = 0; i < pins.Count; i++) ComparePin((JObject)pins[i], definition.Pins[i], definition.Type, where + " pin " + actualPinNames[i], mismatches);

            var attributes = ArrayOf(node, "attributes");
            var expectedAttributeNames = attributes.Select(attribute => (string?)attribute["name"]).ToList();
            var actualAttributeNames = definition.Attributes.Select(attribute => attribute.Name).ToList();
            if (!expectedAttributeNames.SequenceEqual(actualAttributeNames))
                mismatches.Add(where + " attributes: expected [" + string.Join(", ", expectedAttributeNames) + "] but was [" + string.Join(", ", actualAttributeNames) + "]");
            else
                for (var i = 0; i < attributes.Count; i++)
                    CompareAttribute((JObject)attributes[i], definition.Attributes[i], definition.Type, where + " attribute " + actualAttributeNames[i], mismatches);
        }

        private static void ComparePin(JObject pin, OctanePinDefinition actual, int type, string where, List<string> mismatches)
        {
            Check(mismatches, where + " id", (int?)pin["id"] ?? 0, actual.Id);
            Check(mismatches, where + " type", PinTypeOf((string?)pin["type"]), actual.PinType);
            var kindName = (string?)pin["valueKind"] ?? "link";
            if (!s_ValueKinds.TryGetValue(kindName, out var kind)) mismatches.Add(where + ": unknown valueKind " + kindName);
            else Check(mismatches, where + " valueKind", kind, actual.ValueKind);
            CompareDefault(pin["default"], kindName, actual.DefaultText, where + " default", mismatches);
            Check(mismatches, where + " min", (double?)pin["min"], actual.Min);
            Check(mismatches, where + " max", (double?)pin["max"], actual.Max);
            Check(mismatches, where + " minVersion", (int?)pin["minVersion"] ?? 0, actual.MinVersion);
            Check(mismatches, where + " endVersion", (int?)pin["endVersion"], actual.EndVersion);
            Check(mismatches, where + " deprecated", (bool?)pin["deprecated"] ?? false, actual.IsDeprecated);
            Check(mismatches, where + " defaultNodeType", (int?)pin["defaultNodeType"], actual.DefaultNodeType);

            var expectedItems = pin["enumItems"] is JArray items
                ? items.Select(item => (int?)item["value"] + "=" + (string?)item["name"]).ToList()
                : new List<string>();
            var actualItems = actual.EnumValues.Select(value => value.Value + "=" + value.Label).ToList();
            if (!expectedItems.SequenceEqual(actualItems))
                mismatches.Add(where + " enum values: expected [" + string.Join(", ", expectedItems) + "] but was [" + string.Join(", ", actualItems) + "]");
            foreach (var value in actual.EnumValues)
                Check(mismatches, where + " value " + value.Value + " minVersion",
                    (int?)Versions["enumValues"]?[type + "." + actual.Name + "." + value.Value]?["minVersion"] ?? 0, value.MinVersion);
        }

        private static void CompareAttribute(JObject attribute, OctaneAttributeDefinition actual, int type, string where, List<string> mismatches)
        {
            Check(mismatches, where + " minVersion", (int?)Versions["attributes"]?[type + "." + actual.Name]?["minVersion"] ?? 0, actual.MinVersion);
            Check(mismatches, where + " id", (int?)attribute["id"] ?? 0, actual.Id);
            var typeValue = (int?)attribute["typeValue"];
            var typeName = (string?)attribute["type"];
            Check(mismatches, where + " type", typeValue, (int)actual.Type);
            Check(mismatches, where + " type name", (int?)Json["attributeTypes"]?[typeName ?? ""], typeValue);
            var kind = actual.Type switch
            {
                OctaneAttributeType.Bool => "bool",
                OctaneAttributeType.Float => "float",
                OctaneAttributeType.Float2 => "float",
                OctaneAttributeType.Float3 => "float",
                OctaneAttributeType.Float4 => "float",
                OctaneAttributeType.Int => "int",
                OctaneAttributeType.Int2 => "int",
                OctaneAttributeType.Int3 => "int",
                OctaneAttributeType.Int4 => "int",
                OctaneAttributeType.Long => "int",
                OctaneAttributeType.Long2 => "int",
                _ => "string",
            };
            CompareDefault(attribute["default"], kind, actual.DefaultText, where + " default", mismatches);
        }

        /// <summary>Numeric defaults are compared as numbers (float32 for floats, as Octane stores them); floats must also be canonical text.</summary>
        private static void CompareDefault(JToken? expected, string kind, string? actual, string where, List<string> mismatches)
        {
            if (expected == null)
            {
                if (actual != null) mismatches.Add(where + ": the JSON has none but the catalogue has '" + actual + "'");
                return;
            }
            if (actual == null)
            {
                mismatches.Add(where + ": expected " + expected.ToString(Newtonsoft.Json.Formatting.None) + " but the catalogue has none");
                return;
            }
            var components = expected is JArray array ? array.ToList() : new List<JToken> { expected };
            switch (kind)
            {
                case "float":
                case "rgb":
                case "float2":
                case "float3":
                {
                    var floats = components.Select(token => (float)(double)token).ToArray();
                    if (!OctaneText.TryParseFloats(actual, out var parsed) || !parsed.SequenceEqual(floats))
                        mismatches.Add(where + ": expected " + OctaneText.Format(floats) + " but was '" + actual + "'");
                    else if (actual != OctaneText.Format(floats))
                        mismatches.Add(where + ": '" + actual + "' is not canonical text ('" + OctaneText.Format(floats) + "')");
                    break;
                }
                case "int":
                case "int2":
                case "int3":
                case "enum":
                {
                    var longs = components.Select(token => (long)token).ToArray();
                    var parsed = actual.Split(' ').Select(part => long.TryParse(part, NumberStyles.Integer, CultureInfo.InvariantCulture, out var value) ? value : (long?)null).ToArray();
                    if (parsed.Length != longs.Length || parsed.Where((value, i) => value != longs[i]).Any())
                        mismatches.Add(where + ": expected " + string.Join(" ", longs) + " but was '" + actual + "'");
                    break;
                }
                case "bool":
                    Check(mismatches, where, (bool)expected ? "1" : "0", actual);
                    break;
                default:
                    Check(mismatches, where, (string?)expected, actual);
                    break;
            }
        }

        private static JObject FindJsonNode(int type)
        {
            var matches = ArrayOf(Json, "nodes").OfType<JObject>().Where(node => (int?)node["type"] == type).ToList();
            Assert.That(matches, Has.Count.EqualTo(1), "definitions of node type " + type + " in octane-nodes.json");
            return matches[0];
        }

        private static JArray ArrayOf(JObject owner, string name) => owner[name] as JArray ?? new JArray();

        private static OctanePinType? PinTypeOf(string? name)
        {
            var code = (int?)Json["pinTypes"]?[name ?? ""];
            return code.HasValue ? (OctanePinType)code.Value : (OctanePinType?)null;
        }

        private static void Check<T>(List<string> mismatches, string what, T expected, T actual)
        {
            if (!EqualityComparer<T>.Default.Equals(expected, actual))
                mismatches.Add(what + ": expected " + Describe(expected) + " but was " + Describe(actual));
        }

        private static void Check(List<string> mismatches, string what, OctanePinType? expected, OctanePinType actual)
            => Check<OctanePinType?>(mismatches, what, expected, actual);

        private static string Describe(object? value) => value == null ? "null" : "'" + Convert.ToString(value, CultureInfo.InvariantCulture) + "'";
    }
}
