#!/usr/bin/env python3
"""Generates Editor/Octane/Catalogue/OctaneNodeCatalogue.Data.cs from octane-nodes.json and octane-versions.json.

The converter needs the pins and attributes of the Octane node types it emits at run time, without shipping or
parsing the 1 MB JSON inside Unity, so the facts are baked into C#. octane-nodes.json gives pins' minimum versions;
Tools~/octane-versions.json adds those of node types, attributes and enum values, read from OctaneBlender's release
history. OctaneNodeCatalogueTests checks the result against both files again, so a stale or hand-edited file fails.

Usage (from anywhere; python3, standard library only):
    python3 Tools~/generate-catalogue.py [path/to/octane-nodes.json] [--check]

The JSON path defaults to ../shared/reference/octane-nodes.json relative to the package root. With --check nothing
is written: the exit code is 1 when the file on disk differs from what would be generated.
"""

import hashlib
import json
import os
import re
import struct
import sys
from fractions import Fraction

PACKAGE_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_JSON = os.path.join("..", "shared", "reference", "octane-nodes.json")
OUTPUT = os.path.join("Editor", "Octane", "Catalogue", "OctaneNodeCatalogue.Data.cs")
GRAPH_FOLDER = os.path.join(PACKAGE_ROOT, "Editor", "Octane", "Graph")
VERSIONS = os.path.join(PACKAGE_ROOT, "Tools~", "octane-versions.json")

# The node types the converter can emit, in the order they are written. Keep in step with the list in
# Tests/Shared/Octane/OctaneNodeCatalogueTests.cs and with OctaneNodeTypes.cs.
GROUPS = [
    ("Materials", [130, 277, 16, 17, 18, 120, 19, 159]),
    ("Value and constant nodes", [33, 31, 6, 9, 11, 57, 84]),
    ("Image textures", [34, 35, 36, 131]),
    ("Texture operators", [39, 38, 106, 108, 46, 41, 51, 171, 174, 50, 107, 334]),
    ("Transforms and projections", [67, 66, 27, 465, 78]),
    ("Displacement", [80, 97]),
    ("Emission", [54, 53]),
    ("Media", [58]),
    ("Colour management", [163]),
    ("Graph output linkers", [30005, 30007]),
]

VALUE_KINDS = {
    "float": "Float", "rgb": "Rgb", "float2": "Float2", "float3": "Float3", "int": "Int", "int2": "Int2",
    "int3": "Int3", "bool": "Bool", "enum": "Enum", "string": "String", "link": "Link",
}
FLOAT_KINDS = {"float", "rgb", "float2", "float3"}
INT_KINDS = {"int", "int2", "int3", "enum"}

FLOAT_ATTRIBUTES = {"AT_FLOAT", "AT_FLOAT2", "AT_FLOAT3", "AT_FLOAT4"}
INT_ATTRIBUTES = {"AT_INT", "AT_INT2", "AT_INT3", "AT_INT4", "AT_LONG", "AT_LONG2"}
TEXT_ATTRIBUTES = {"AT_STRING", "AT_FILENAME"}


class GenerationError(Exception):
    pass


# ---------------------------------------------------------------------------------------------------------------
# Canonical value text, byte-identical to MaterialConverter.Octane.OctaneText.Format


def to_float32(value):
    return struct.unpack("<f", struct.pack("<f", value))[0]


def parse_float32(text):
    """The float32 nearest to the decimal text (ties to even), as float.Parse does; no double-rounding error."""
    exact = Fraction(text)
    largest = struct.unpack("<f", struct.pack("<I", 0x7F7FFFFF))[0]
    if abs(exact) > largest:
        # Beyond float.MaxValue: it rounds down to it up to half an ulp past it (2^128 - 2^103), else to infinity.
        if abs(exact) >= Fraction(2 ** 128 - 2 ** 103):
            return float("inf") if exact > 0 else float("-inf")
        return largest if exact > 0 else -largest
    bits = struct.unpack("<I", struct.pack("<f", float(text)))[0]
    best = None
    for candidate_bits in (bits - 1, bits, bits + 1):
        if candidate_bits < 0 or candidate_bits > 0xFFFFFFFF:
            continue
        candidate = struct.unpack("<f", struct.pack("<I", candidate_bits))[0]
        if candidate != candidate or candidate in (float("inf"), float("-inf")):
            continue
        key = (abs(Fraction(candidate) - exact), candidate_bits & 1)
        if best is None or key < best[0]:
            best = (key, candidate)
    return best[1]


def format_float(value):
    """Shortest '%.{p}g' text (p = 1..9) that reads back to the same float32, laid out as %g does, like OctaneText.Format(float)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise GenerationError("not a number: %r" % (value,))
    single = to_float32(float(value))
    if single != single or single in (float("inf"), float("-inf")):
        raise GenerationError("not a finite float32: %r" % (value,))
    if single == 0.0:
        return "0"
    text = "%.9g" % single
    for precision in range(1, 10):
        candidate = "%.*g" % (precision, single)
        if parse_float32(candidate) == single:
            text = candidate
            break
    return lay_out(text)


def lay_out(text):
    """Plain digits for decimal exponents -4..7, else d.ddde+XX: the layout of OctaneText.Format and of C's %g."""
    negative = text.startswith("-")
    if negative:
        text = text[1:]
    mantissa, _, exponent_text = text.lower().partition("e")
    exponent = int(exponent_text) if exponent_text else 0
    integer_digits = mantissa.find(".") if "." in mantissa else len(mantissa)
    digits = mantissa.replace(".", "")
    exponent += integer_digits - 1
    leading = 0
    while leading < len(digits) - 1 and digits[leading] == "0":
        leading += 1
    digits = digits[leading:].rstrip("0")
    exponent -= leading
    if exponent < -4 or exponent >= 8:
        laid_out = digits[0] + ("." + digits[1:] if len(digits) > 1 else "") + ("e-" if exponent < 0 else "e+") + "%02d" % abs(exponent)
    elif exponent < 0:
        laid_out = "0." + "0" * (-exponent - 1) + digits
    elif len(digits) <= exponent + 1:
        laid_out = digits + "0" * (exponent + 1 - len(digits))
    else:
        laid_out = digits[:exponent + 1] + "." + digits[exponent + 1:]
    return "-" + laid_out if negative else laid_out


def format_int(value):
    if isinstance(value, bool) or not isinstance(value, int):
        raise GenerationError("not an integer: %r" % (value,))
    return str(value)


def format_bool(value):
    if not isinstance(value, bool):
        raise GenerationError("not a bool: %r" % (value,))
    return "1" if value else "0"


def components(value):
    return value if isinstance(value, list) else [value]


def pin_default_text(pin, kind):
    if "default" not in pin:
        return None
    value = pin["default"]
    if kind in FLOAT_KINDS:
        return " ".join(format_float(v) for v in components(value))
    if kind in INT_KINDS:
        return " ".join(format_int(v) for v in components(value))
    if kind == "bool":
        return format_bool(value)
    if kind == "string":
        if not isinstance(value, str):
            raise GenerationError("string pin with a non-string default: %r" % (value,))
        return value
    raise GenerationError("a %s pin has a default: %r" % (kind, value))


def attribute_default_text(attribute):
    if "default" not in attribute:
        return None
    value = attribute["default"]
    type_name = attribute["type"]
    if type_name == "AT_BOOL":
        return format_bool(value)
    if type_name in FLOAT_ATTRIBUTES:
        return " ".join(format_float(v) for v in components(value))
    if type_name in INT_ATTRIBUTES:
        return " ".join(format_int(v) for v in components(value))
    if type_name in TEXT_ATTRIBUTES and isinstance(value, str):
        return value
    raise GenerationError("attribute %s of type %s has a default the generator cannot write: %r"
                          % (attribute["name"], type_name, value))


# ---------------------------------------------------------------------------------------------------------------
# C# literals


def cs_string(text):
    out = ['"']
    for ch in text:
        code = ord(ch)
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\r":
            out.append("\\r")
        elif ch == "\t":
            out.append("\\t")
        elif code < 0x20 or code > 0x7E:
            if code > 0xFFFF:
                out.append("\\U%08X" % code)
            else:
                out.append("\\u%04X" % code)
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def cs_double(value):
    """A round-trip ('R') double literal; ranges the definitions leave open are omitted before this is called."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise GenerationError("not a number: %r" % (value,))
    number = float(value)
    if number != number or number in (float("inf"), float("-inf")):
        raise GenerationError("unbounded range value %r: leave the bound out instead" % (value,))
    return repr(number)


def cs_int(value):
    return format_int(value)


# ---------------------------------------------------------------------------------------------------------------
# C# enums, read from the source so the generator names members exactly as they are declared


def read_cs_enum(file_name, enum_name):
    path = os.path.join(GRAPH_FOLDER, file_name)
    with open(path, encoding="utf-8") as handle:
        source = handle.read()
    body = re.search(r"enum\s+" + enum_name + r"\s*\{(.*?)\}", source, re.S)
    if body is None:
        raise GenerationError("no enum %s in %s" % (enum_name, path))
    members = {}
    for name, value in re.findall(r"(\w+)\s*=\s*(-?\d+)", body.group(1)):
        members[int(value)] = name
    return members


# ---------------------------------------------------------------------------------------------------------------
# Generation


def pascal(type_name):
    parts = type_name.split("_")
    if parts and parts[0] == "NT":
        parts = parts[1:]
    return "".join(part[:1].upper() + part[1:].lower() for part in parts if part)


class Versions:
    """The minimum versions of node types, attributes and enum values (Tools~/octane-versions.json), checked against the definitions."""

    def __init__(self, versions, nodes_by_type):
        self.nodes = {}
        self.attributes = {}
        self.enum_values = {}
        for key, entry in versions.get("nodes", {}).items():
            self.nodes[int(key)] = self.version_of("node " + key, entry)
        for key, entry in versions.get("attributes", {}).items():
            node_type, name = self.split(key, 2)
            node = self.only_node(nodes_by_type, node_type, key)
            if not any(attribute["name"] == name for attribute in node["attributes"]):
                raise GenerationError("octane-versions.json: node %d has no attribute %s" % (node_type, name))
            self.attributes[(node_type, name)] = self.version_of(key, entry)
        for key, entry in versions.get("enumValues", {}).items():
            node_type, pin_name, value = self.split(key, 3)
            node = self.only_node(nodes_by_type, node_type, key)
            pins = [pin for pin in node["pins"] if pin["name"] == pin_name]
            if not pins or not any(item["value"] == int(value) for item in pins[0].get("enumItems", [])):
                raise GenerationError("octane-versions.json: %s names no enum value of the definitions" % key)
            self.enum_values[(node_type, pin_name, int(value))] = self.version_of(key, entry)
        for key, entry in versions.get("pinsChecked", {}).items():
            node = self.only_node(nodes_by_type, int(key), key)
            names = {pin["name"] for pin in node["pins"]}
            for pin_name in entry.get("pins", []):
                if pin_name not in names:
                    raise GenerationError("octane-versions.json: pinsChecked %s names no pin %s" % (key, pin_name))

    @staticmethod
    def split(key, parts):
        pieces = key.split(".")
        if len(pieces) != parts or not pieces[0].isdigit():
            raise GenerationError("octane-versions.json: malformed key %r" % key)
        pieces[0] = int(pieces[0])
        return pieces

    @staticmethod
    def only_node(nodes_by_type, node_type, key):
        candidates = nodes_by_type.get(node_type, [])
        if len(candidates) != 1:
            raise GenerationError("octane-versions.json: %s names node type %d, which the definitions do not have once" % (key, node_type))
        return candidates[0]

    @staticmethod
    def version_of(key, entry):
        value = entry.get("minVersion") if isinstance(entry, dict) else None
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise GenerationError("octane-versions.json: %s has no minVersion integer" % key)
        if not entry.get("evidence"):
            raise GenerationError("octane-versions.json: %s gives no evidence" % key)
        return value

    def node(self, node_type):
        if node_type not in self.nodes:
            raise GenerationError("octane-versions.json has no minimum version for node type %d" % node_type)
        return self.nodes[node_type]


class Generator:
    def __init__(self, data, versions):
        self.data = data
        self.pin_type_codes = data["pinTypes"]
        self.attribute_type_codes = data["attributeTypes"]
        self.pin_type_members = read_cs_enum("OctanePinType.cs", "OctanePinType")
        self.attribute_type_members = read_cs_enum("OctaneAttributeType.cs", "OctaneAttributeType")
        self.enum_lists = []  # (method name, tuple of (value, label))
        self.enum_list_names = {}
        self.enum_list_users = {}
        self.nodes_by_type = {}
        for node in data["nodes"]:
            self.nodes_by_type.setdefault(node["type"], []).append(node)
        self.versions = Versions(versions, self.nodes_by_type)

    def pin_type(self, name):
        if name not in self.pin_type_codes:
            raise GenerationError("unknown pin type %s" % name)
        code = self.pin_type_codes[name]
        if code not in self.pin_type_members:
            raise GenerationError("OctanePinType has no member for %s (%d)" % (name, code))
        return "OctanePinType." + self.pin_type_members[code]

    def attribute_type(self, attribute):
        code = attribute["typeValue"]
        if self.attribute_type_codes.get(attribute["type"]) != code:
            raise GenerationError("attribute %s: type %s does not match typeValue %d"
                                  % (attribute["name"], attribute["type"], code))
        if code not in self.attribute_type_members:
            raise GenerationError("OctaneAttributeType has no member for %s (%d)" % (attribute["type"], code))
        return "OctaneAttributeType." + self.attribute_type_members[code]

    def enum_list(self, node_type, pin):
        if not pin.get("enumItems"):
            raise GenerationError("enum pin %s has no enum items" % pin["name"])
        items = tuple((format_int(item["value"]), item["name"], self.versions.enum_values.get((node_type, pin["name"], item["value"]), 0))
                      for item in pin["enumItems"])
        user = "%d.%s" % (node_type, pin["name"])
        if items in self.enum_list_names:
            name = self.enum_list_names[items]
            self.enum_list_users[name].append(user)
            return name
        base = identifier(pin["name"]) + "Values"
        name = base
        taken = {existing for existing, _ in self.enum_lists}
        suffix = 2
        while name in taken:
            name = base + str(suffix)
            suffix += 1
        self.enum_lists.append((name, items))
        self.enum_list_names[items] = name
        self.enum_list_users[name] = [user]
        return name

    def pin_line(self, node, pin):
        where = "node %d pin %s" % (node["type"], pin.get("name"))
        kind_name = pin.get("valueKind", "link")
        if kind_name not in VALUE_KINDS:
            raise GenerationError("%s: unknown value kind %s" % (where, kind_name))
        arguments = [
            cs_string(pin["name"]),
            cs_int(pin.get("id", 0)),
            self.pin_type(pin["type"]),
            "OctaneValueKind." + VALUE_KINDS[kind_name],
        ]
        try:
            default = pin_default_text(pin, kind_name)
        except GenerationError as error:
            raise GenerationError("%s: %s" % (where, error))
        named = []
        if default is not None:
            named.append("defaultText: " + cs_string(default))
        if pin.get("min") is not None:
            named.append("min: " + cs_double(pin["min"]))
        if pin.get("max") is not None:
            named.append("max: " + cs_double(pin["max"]))
        if kind_name == "enum" or "enumItems" in pin:
            if kind_name != "enum":
                raise GenerationError("%s: enum items on a %s pin" % (where, kind_name))
            named.append("enumValues: " + self.enum_list(node["type"], pin) + "()")
        if pin.get("minVersion", 0) != 0:
            named.append("minVersion: " + cs_int(pin["minVersion"]))
        if pin.get("endVersion") is not None:
            named.append("endVersion: " + cs_int(pin["endVersion"]))
        elif pin.get("deprecated"):
            raise GenerationError("%s: deprecated without an endVersion" % where)
        if pin.get("defaultNodeType") is not None:
            named.append("defaultNodeType: " + cs_int(pin["defaultNodeType"]))
        return "new OctanePinDefinition(" + ", ".join(arguments + named) + "),"

    def attribute_line(self, node, attribute):
        arguments = [
            cs_string(attribute["name"]),
            cs_int(attribute.get("id", 0)),
            self.attribute_type(attribute),
        ]
        try:
            default = attribute_default_text(attribute)
        except GenerationError as error:
            raise GenerationError("node %d: %s" % (node["type"], error))
        if default is not None:
            arguments.append(cs_string(default))
        min_version = self.versions.attributes.get((node["type"], attribute["name"]), 0)
        if min_version != 0:
            arguments.append("minVersion: " + cs_int(min_version))
        return "new OctaneAttributeDefinition(" + ", ".join(arguments) + "),"

    def node(self, node_type):
        candidates = self.nodes_by_type.get(node_type, [])
        if len(candidates) != 1:
            raise GenerationError("node type %d: %d definitions in the JSON, expected exactly one"
                                  % (node_type, len(candidates)))
        node = candidates[0]
        names = [pin["name"] for pin in node["pins"]]
        if len(names) != len(set(names)):
            raise GenerationError("node type %d has duplicate pin names" % node_type)
        names = [attribute["name"] for attribute in node["attributes"]]
        if len(names) != len(set(names)):
            raise GenerationError("node type %d has duplicate attribute names" % node_type)
        if not node.get("outputs"):
            raise GenerationError("node type %d has no output" % node_type)
        return node

    def generate(self, source_label, source_hash, versions_hash):
        lines = []
        emit = lines.append
        emit("// Generated file, do not edit: written by Tools~/generate-catalogue.py from")
        emit("// " + source_label + " (relative to the package root; sha256 " + source_hash[:16] + ")")
        emit("// and Tools~/octane-versions.json (sha256 " + versions_hash[:16] + ").")
        emit("// To change it, change the JSON files or the generator and run `python3 Tools~/generate-catalogue.py`.")
        emit("// OctaneNodeCatalogueTests checks every entry against both files.")
        emit("using System;")
        emit("using System.Collections.Generic;")
        emit("using MaterialConverter.Octane.Graph;")
        emit("")
        emit("namespace MaterialConverter.Octane.Catalogue")
        emit("{")
        emit("    public static partial class OctaneNodeCatalogue")
        emit("    {")

        methods = []
        bodies = []
        for title, node_types in GROUPS:
            methods.append((title, []))
            for node_type in node_types:
                node = self.node(node_type)
                method = "Create" + pascal(node["typeName"])
                if any(method == existing for _, group in methods for existing in group):
                    raise GenerationError("two nodes would share the method name " + method)
                methods[-1][1].append(method)
                bodies.append(self.node_method(node, method))

        emit("        /// <summary>The definitions of every node type the converter can emit, in a fixed order.</summary>")
        emit("        private static IEnumerable<OctaneNodeDefinition> CreateDefinitions()")
        emit("        {")
        emit("            return new[]")
        emit("            {")
        for index, (title, group) in enumerate(methods):
            if index > 0:
                emit("")
            emit("                // " + title)
            for method in group:
                emit("                " + method + "(),")
        emit("            };")
        emit("        }")
        for body in bodies:
            emit("")
            lines.extend(body)
        emit("")
        emit("        // Enum items, one method per distinct list, named after the first pin that uses it. Each call")
        emit("        // returns a new array so that no two pin definitions share a mutable list.")
        for name, items in self.enum_lists:
            emit("")
            emit("        /// <summary>Enum items of " + ", ".join(self.enum_list_users[name]) + " (node type.pin name).</summary>")
            emit("        private static OctaneEnumValue[] " + name + "() => new[]")
            emit("        {")
            for value, label, min_version in items:
                emit("            new OctaneEnumValue(" + value + ", " + cs_string(label) + ("" if min_version == 0 else ", " + cs_int(min_version)) + "),")
            emit("        };")
        emit("    }")
        emit("}")
        return "\n".join(lines) + "\n"

    def node_method(self, node, method):
        lines = []
        emit = lines.append
        emit("        /// <summary>" + xml_text("%d %s (%s)." % (node["type"], node["name"], node["typeName"])) + "</summary>")
        emit("        private static OctaneNodeDefinition " + method + "() => new OctaneNodeDefinition(")
        emit("            " + ", ".join([
            cs_int(node["type"]), cs_string(node["name"]), cs_string(node["typeName"]),
            self.pin_type(node["outputs"][0]["pinType"])]) + ",")
        if node["pins"]:
            emit("            new[]")
            emit("            {")
            for pin in node["pins"]:
                emit("                " + self.pin_line(node, pin))
            emit("            },")
        else:
            emit("            Array.Empty<OctanePinDefinition>(),")
        close = ")" if self.versions.node(node["type"]) == 0 else ", minVersion: " + cs_int(self.versions.node(node["type"])) + ")"
        if node["attributes"]:
            emit("            new[]")
            emit("            {")
            for attribute in node["attributes"]:
                emit("                " + self.attribute_line(node, attribute))
            emit("            }" + close + ";")
        else:
            emit("            Array.Empty<OctaneAttributeDefinition>()" + close + ";")
        return lines


def identifier(pin_name):
    """A PascalCase C# identifier from a pin name ("customAov" -> "CustomAov", "black_level" -> "BlackLevel")."""
    parts = [part for part in re.split(r"[^0-9A-Za-z]+", pin_name) if part]
    name = "".join(part[:1].upper() + part[1:] for part in parts)
    return name if name and not name[0].isdigit() else "Pin" + name


def xml_text(text):
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def source_label_for(json_path):
    """The JSON path as written in the header: relative to the package root, with forward slashes."""
    relative = os.path.relpath(os.path.abspath(json_path), PACKAGE_ROOT)
    return relative.replace(os.sep, "/")


def main(argv):
    arguments = [argument for argument in argv[1:] if argument != "--check"]
    check = "--check" in argv[1:]
    if len(arguments) > 1 or any(argument.startswith("-") for argument in arguments):
        sys.stderr.write(__doc__)
        return 2
    json_path = arguments[0] if arguments else os.path.join(PACKAGE_ROOT, DEFAULT_JSON)
    with open(json_path, "rb") as handle:
        raw = handle.read()
    data = json.loads(raw.decode("utf-8"))
    with open(VERSIONS, "rb") as handle:
        versions_raw = handle.read()
    try:
        text = Generator(data, json.loads(versions_raw.decode("utf-8"))).generate(
            source_label_for(json_path), hashlib.sha256(raw).hexdigest(), hashlib.sha256(versions_raw).hexdigest())
    except GenerationError as error:
        sys.stderr.write("generate-catalogue: " + str(error) + "\n")
        return 1
    output_path = os.path.join(PACKAGE_ROOT, OUTPUT)
    if check:
        try:
            with open(output_path, encoding="utf-8", newline="") as handle:
                current = handle.read()
        except FileNotFoundError:
            current = None
        if current != text:
            sys.stderr.write("generate-catalogue: " + OUTPUT + " is out of date; run Tools~/generate-catalogue.py\n")
            return 1
        return 0
    with open(output_path, "w", encoding="utf-8", newline="\n") as handle:
        handle.write(text)
    print("wrote " + OUTPUT.replace(os.sep, "/"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
