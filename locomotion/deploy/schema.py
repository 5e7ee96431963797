"""policy.json against its JSON schema (deploy/policy_schema.json): the subset of JSON Schema that file uses
(type, required, properties, additionalProperties, items, enum, const, pattern, minimum), so reading an
export needs no jsonschema package. The first problem is one line naming its path in the document."""

from __future__ import annotations

import json
import re
from functools import cache
from pathlib import Path

SCHEMA_PATH = Path(__file__).resolve().parent / "policy_schema.json"
_TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
}


@cache
def policy_schema() -> dict:
    return json.loads(SCHEMA_PATH.read_text())


def problem(doc, schema: dict, where: str = "") -> str | None:
    """The first way doc breaks schema, as "<path>: <what>"; None when it conforms."""
    at = where or "(top)"
    if "const" in schema and doc != schema["const"]:
        return f"{at}: {doc!r}, expected {schema['const']!r}"
    if "enum" in schema and doc not in schema["enum"]:
        return f"{at}: {doc!r} is not one of {', '.join(map(str, schema['enum']))}"
    if "type" in schema:
        kinds = [schema["type"]] if isinstance(schema["type"], str) else schema["type"]
        if not any(_TYPES[k](doc) for k in kinds):
            return f"{at}: {type(doc).__name__} {json.dumps(doc)[:60]}, expected {' or '.join(kinds)}"
    if isinstance(doc, str) and "pattern" in schema and not re.search(schema["pattern"], doc):
        return f"{at}: {doc!r} does not match {schema['pattern']}"
    if _TYPES["number"](doc) and "minimum" in schema and doc < schema["minimum"]:
        return f"{at}: {doc} is below {schema['minimum']}"
    if isinstance(doc, dict):
        missing = [k for k in schema.get("required", []) if k not in doc]
        if missing:
            return f"{at}: lacks {', '.join(missing)}"
        props, extra = schema.get("properties", {}), schema.get("additionalProperties", True)
        for k, v in doc.items():
            sub = props.get(k, extra)
            if sub is False:
                return f"{where}.{k}".lstrip(".") + ": not a field of this format"
            if isinstance(sub, dict) and (p := problem(v, sub, f"{where}.{k}".lstrip("."))):
                return p
    if isinstance(doc, list) and isinstance(schema.get("items"), dict):
        for i, v in enumerate(doc):
            if p := problem(v, schema["items"], f"{where}[{i}]"):
                return p
    return None
