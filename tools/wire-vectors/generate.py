#!/usr/bin/python3
"""Writes the wire vectors' .bin files from their JSON descriptions with the official Python Thrift library.

Usage: generate.py [--idl DIR] [--vectors DIR] [--out DIR]

  --idl      the IDL to generate Python code from (default: thrift/ of this repository)
  --vectors  the folder of the vector descriptions, <name>.json (default: testdata/wire-vectors)
  --out      where the .bin files go (default: the --vectors folder, i.e. regenerate the committed bytes)

`thrift -r --gen py` turns our IDL into Python in a temporary folder; each vector's JSON value is built with those
generated classes and written with TCompactProtocol and strict TBinaryProtocol, raw, without transport framing. Neither
the C# code nor its Thrift runtime takes part, so the bytes are independent evidence for the C# tests: .ci/run writes
them into a temporary folder and fails if they differ from the committed ones. The JSON notation is described in
testdata/wire-vectors/README.md.
"""
import argparse
import base64
import importlib
import json
import math
import os
import re
import subprocess
import sys
import tempfile

try:
    from thrift.Thrift import TApplicationException, TMessageType, TType
    from thrift.protocol import TBinaryProtocol, TCompactProtocol
    from thrift.transport import TTransport
except ImportError:
    sys.exit("generate.py: the Python Thrift library is missing; install it with: apt-get install -y python3-thrift "
             "(and run this script with /usr/bin/python3)")

REPOSITORY = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

PROTOCOLS = {
    "compact": lambda transport: TCompactProtocol.TCompactProtocol(transport),
    # Strict: the version word and the method name's length first, as every Thrift library writes by default.
    "binary": lambda transport: TBinaryProtocol.TBinaryProtocol(transport, strictRead=True, strictWrite=True),
}

MESSAGE_TYPES = {"CALL": TMessageType.CALL, "REPLY": TMessageType.REPLY, "EXCEPTION": TMessageType.EXCEPTION}

SPECIAL_DOUBLES = {"Infinity": math.inf, "-Infinity": -math.inf, "NaN": math.nan}


class VectorError(Exception):
    """A vector description that cannot be built: names the vector and the JSON path."""


def python_packages(idl):
    """Maps each IDL file name (math.thrift) to its Python package (MMIStandard.math) from its `namespace py` line."""
    packages = {}
    for name in sorted(os.listdir(idl)):
        if name.endswith(".thrift"):
            with open(os.path.join(idl, name), encoding="utf-8") as stream:
                match = re.search(r"^\s*namespace\s+py\s+([\w.]+)", stream.read(), re.MULTILINE)
            if not match:
                raise VectorError(f"{name} has no 'namespace py' line")
            packages[name] = match.group(1)
    return packages


def generate_python(idl, target):
    """Runs the Thrift compiler on every IDL file (all reachable from mmi.thrift, -r follows the includes)."""
    try:
        subprocess.run(["thrift", "-r", "--gen", "py", "-out", target, os.path.join(idl, "mmi.thrift")], check=True)
    except FileNotFoundError:
        sys.exit("generate.py: the Thrift compiler is missing; install it with: apt-get install -y thrift-compiler")
    sys.path.insert(0, target)


class Model:
    """The generated Python modules, looked up by IDL file, struct, enum or service name."""

    def __init__(self, packages):
        self.packages = packages
        self.types = {package: importlib.import_module(package + ".ttypes") for package in packages.values()}
        self.enums = {}
        for module in self.types.values():
            for name, value in vars(module).items():
                if isinstance(value, type) and hasattr(value, "_NAMES_TO_VALUES"):
                    self.enums[name] = value._NAMES_TO_VALUES

    def struct(self, idl_file, name):
        package = self.packages.get(idl_file)
        if package is None:
            raise VectorError(f"idl_file {idl_file} is not in the IDL")
        cls = getattr(self.types[package], name, None)
        if cls is None or not hasattr(cls, "thrift_spec"):
            raise VectorError(f"{idl_file} has no struct {name}")
        return cls

    def service(self, name):
        found = []
        for package in self.packages.values():
            try:
                found.append(importlib.import_module(f"{package}.{name}"))
            except ModuleNotFoundError:
                pass
        if len(found) != 1:
            raise VectorError(f"service {name} is defined {len(found)} times in the IDL, expected once")
        return found[0]

    def enum_value(self, token, where):
        """Vector enums are {"enum", "name", "value"}; the name must be that value's name in the generated enum."""
        if set(token) != {"enum", "name", "value"}:
            raise VectorError(f"{where}: an enum needs exactly enum, name and value, found {sorted(token)}")
        enum, name, value = token["enum"], token["name"], token["value"]
        if enum == "TApplicationExceptionType":
            expected = getattr(TApplicationException, name, None)
        else:
            if enum not in self.enums:
                raise VectorError(f"{where}: no enum {enum} in the IDL")
            expected = self.enums[enum].get(name)
        if expected != value:
            raise VectorError(f"{where}: {enum}.{name} is {expected} in the IDL, the vector says {value}")
        return value


def build(model, token, ttype, spec, where):
    """Turns a JSON token into the Python value the generated code writes for a field of type (ttype, spec)."""
    if ttype == TType.STRUCT:
        cls = spec[0]
        if not isinstance(token, dict):
            raise VectorError(f"{where}: expected an object for {cls.__name__}")
        fields = {field[2]: field for field in cls.thrift_spec if field is not None}
        value = cls()
        for key, item in token.items():
            if key not in fields:
                raise VectorError(f"{where}: {cls.__name__} has no field {key}")
            _, field_type, _, field_spec, _ = fields[key]
            setattr(value, key, build(model, item, field_type, field_spec, f"{where}.{key}"))
        try:
            value.validate()
        except Exception as error:  # the generated validate raises TProtocolException for a missing required field
            raise VectorError(f"{where}: {error}") from error
        return value
    if ttype == TType.LIST or ttype == TType.SET:
        element_type, element_spec, _ = spec
        if not isinstance(token, list):
            raise VectorError(f"{where}: expected an array")
        items = [build(model, item, element_type, element_spec, f"{where}[{i}]") for i, item in enumerate(token)]
        return items if ttype == TType.LIST else set(items)
    if ttype == TType.MAP:
        key_type, key_spec, value_type, value_spec, _ = spec
        if key_type == TType.STRUCT:
            # A struct-keyed map is an array of [key, value] pairs in the vectors.
            if not isinstance(token, list) or any(not isinstance(p, list) or len(p) != 2 for p in token):
                raise VectorError(f"{where}: a struct-keyed map is an array of [key, value] pairs")
            pairs = [(build(model, k, key_type, key_spec, f"{where}[{i}].key"),
                      build(model, v, value_type, value_spec, f"{where}[{i}].value")) for i, (k, v) in enumerate(token)]
        else:
            if not isinstance(token, dict):
                raise VectorError(f"{where}: expected an object for a map")
            pairs = [(build(model, k, key_type, key_spec, f"{where}.key"),
                      build(model, v, value_type, value_spec, f"{where}.{k}")) for k, v in token.items()]
        # dicts keep insertion order, and the generated code writes a map in iteration order: the order listed.
        return dict(pairs)
    if ttype == TType.STRING:
        if spec == "BINARY":
            if not isinstance(token, dict) or set(token) != {"base64"}:
                raise VectorError(f"{where}: binary is {{\"base64\": ...}}")
            return base64.b64decode(token["base64"], validate=True)
        if not isinstance(token, str):
            raise VectorError(f"{where}: expected a string")
        return token
    if ttype == TType.DOUBLE:
        if isinstance(token, dict):
            if set(token) != {"double"} or token["double"] not in SPECIAL_DOUBLES:
                raise VectorError(f"{where}: a special double is {{\"double\": \"Infinity\" | \"-Infinity\" | \"NaN\"}}")
            return SPECIAL_DOUBLES[token["double"]]
        if isinstance(token, bool) or not isinstance(token, (int, float)):
            raise VectorError(f"{where}: expected a number")
        return float(token)
    if ttype == TType.BOOL:
        if not isinstance(token, bool):
            raise VectorError(f"{where}: expected true or false")
        return token
    if ttype in (TType.BYTE, TType.I16, TType.I32, TType.I64):
        if isinstance(token, dict):
            if ttype != TType.I32:
                raise VectorError(f"{where}: only i32 fields hold enums")
            return model.enum_value(token, where)
        if isinstance(token, bool) or not isinstance(token, int):
            raise VectorError(f"{where}: expected an integer")
        return token
    raise VectorError(f"{where}: unsupported Thrift type {ttype}")


def writer(model, name, vector):
    """Returns a function that writes the vector's content to a protocol."""
    if "service" not in vector:
        cls = model.struct(vector["idl_file"], vector["type"])
        value = build(model, vector["value"], TType.STRUCT, (cls, cls.thrift_spec), name)
        return value.write

    header = (vector["method"], vector["message_type"], vector["seqid"])
    message_type = MESSAGE_TYPES.get(header[1]["name"])
    if message_type != header[1]["value"]:
        raise VectorError(f"{name}: message_type {header[1]} is not one of {MESSAGE_TYPES}")
    bodies = [key for key in ("args", "result", "exception") if key in vector]
    if len(bodies) != 1:
        raise VectorError(f"{name}: a message has exactly one of args, result, exception; found {bodies}")
    if bodies[0] == "exception":
        exception = vector["exception"]
        body = TApplicationException(model.enum_value(exception["type"], f"{name}.exception.type"), exception["message"])
    else:
        module = model.service(vector["service"])
        cls = getattr(module, f"{header[0]}_{bodies[0]}", None)
        if cls is None:
            raise VectorError(f"{name}: service {vector['service']} has no method {header[0]}")
        body = build(model, vector[bodies[0]], TType.STRUCT, (cls, cls.thrift_spec), f"{name}.{bodies[0]}")

    def write(protocol):
        protocol.writeMessageBegin(header[0], message_type, header[2])
        body.write(protocol)
        protocol.writeMessageEnd()

    return write


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--idl", default=os.path.join(REPOSITORY, "thrift"))
    parser.add_argument("--vectors", default=os.path.join(REPOSITORY, "testdata", "wire-vectors"))
    parser.add_argument("--out")
    arguments = parser.parse_args()
    out = arguments.out or arguments.vectors
    os.makedirs(out, exist_ok=True)

    with tempfile.TemporaryDirectory() as generated:
        generate_python(arguments.idl, generated)
        model = Model(python_packages(arguments.idl))
        # The generated classes define __eq__ without __hash__, so they cannot be dict keys; the one struct-keyed map
        # (MMIRegisterService.GetAvailableMMUs) only needs them to be distinct keys, which identity hashing gives.
        for module in model.types.values():
            for value in vars(module).values():
                if isinstance(value, type) and hasattr(value, "thrift_spec") and value.__hash__ is None:
                    value.__hash__ = object.__hash__

        count = 0
        for file in sorted(os.listdir(arguments.vectors)):
            if not file.endswith(".json"):
                continue
            name = file[:-len(".json")]
            with open(os.path.join(arguments.vectors, file), encoding="utf-8") as stream:
                vector = json.load(stream)
            write = writer(model, name, vector)
            encodings = vector["encodings"]
            if set(encodings) != set(PROTOCOLS):
                raise VectorError(f"{name}: encodings must name {sorted(PROTOCOLS)}, found {sorted(encodings)}")
            for protocol, target in encodings.items():
                if target != f"{name}.{protocol}.bin":
                    raise VectorError(f"{name}: the {protocol} file must be {name}.{protocol}.bin, not {target}")
                buffer = TTransport.TMemoryBuffer()
                write(PROTOCOLS[protocol](buffer))
                with open(os.path.join(out, target), "wb") as stream:
                    stream.write(buffer.getvalue())
                count += 1
        print(f"wrote {count} files for {count // len(PROTOCOLS)} vectors into {out}")


if __name__ == "__main__":
    try:
        main()
    except VectorError as error:
        sys.exit(f"generate.py: {error}")
