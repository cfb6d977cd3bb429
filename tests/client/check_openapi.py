#!/usr/bin/python3
"""Checks schemas/openapi.json: well-formed, references resolve, schemas are valid JSON Schema,
the operations are exactly those of docs/api.md's endpoint table, and the examples in docs/api.md
validate. With --server URL --job ID it also asks a running disphd every operation and checks that
the status (and media type) of each answer is one the document lists.

usage: check_openapi.py SOURCE_DIR [--server URL --job ID]
"""
import json
import pathlib
import re
import sys
import urllib.error
import urllib.request

import jsonschema

METHODS = ("get", "put", "post", "delete", "patch", "head", "options")
failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def resolve_pointer(doc, pointer):
    node = doc
    for part in pointer.lstrip("/").split("/") if pointer not in ("", "/") else []:
        part = part.replace("~1", "/").replace("~0", "~")
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node


def check_refs(node, doc, base_dir, where="#"):
    if isinstance(node, dict):
        ref = node.get("$ref")
        if isinstance(ref, str):
            target, _, fragment = ref.partition("#")
            try:
                referred = doc if not target else json.loads((base_dir / target).read_text())
                resolve_pointer(referred, fragment)
            except (OSError, ValueError, KeyError, IndexError) as err:
                fail(f"{where}: $ref {ref} does not resolve ({err})")
        for key, value in node.items():
            check_refs(value, doc, base_dir, f"{where}/{key}")
    elif isinstance(node, list):
        for i, value in enumerate(node):
            check_refs(value, doc, base_dir, f"{where}/{i}")


def operations(doc):
    for path, item in doc["paths"].items():
        for method in METHODS:
            if method in item:
                yield method.upper(), path, item, item[method]


def documented_operations(api_md):
    rows = re.findall(r"^\|\s*`([A-Z]+)`\s*\|\s*`(/[^`]*)`\s*\|", api_md, re.MULTILINE)
    return {(method, path) for method, path in rows}


def static_checks(source):
    doc = json.loads((source / "schemas/openapi.json").read_text())
    if not str(doc.get("openapi", "")).startswith("3.1"):
        fail("openapi must be 3.1.x")
    for key in ("title", "version"):
        if not doc.get("info", {}).get(key):
            fail(f"info.{key} missing")
    check_refs(doc, doc, source / "schemas")

    seen_ids = set()
    for method, path, item, op in operations(doc):
        op_id = op.get("operationId")
        if not op_id or op_id in seen_ids:
            fail(f"{method} {path}: operationId missing or repeated")
        seen_ids.add(op_id)
        if not op.get("responses"):
            fail(f"{method} {path}: no responses")
        declared = {p["name"] for p in item.get("parameters", []) + op.get("parameters", [])
                    if p.get("in") == "path" and p.get("required")}
        for name in re.findall(r"{(\w+)}", path):
            if name not in declared:
                fail(f"{method} {path}: path parameter {name} not declared as required")

    for name, schema in doc["components"]["schemas"].items():
        try:
            jsonschema.Draft202012Validator.check_schema(schema)
        except jsonschema.SchemaError as err:
            fail(f"components.schemas.{name} is not valid JSON Schema: {err.message}")

    api_md = (source / "docs/api.md").read_text()
    in_doc = {(m, p) for m, p, _, _ in operations(doc)}
    in_md = documented_operations(api_md)
    for m, p in sorted(in_doc - in_md):
        fail(f"{m} {p} is in openapi.json but not in docs/api.md")
    for m, p in sorted(in_md - in_doc):
        fail(f"{m} {p} is in docs/api.md but not in openapi.json")

    # The job and problem examples of docs/api.md follow their schemas.
    resolver = jsonschema.RefResolver("", doc)
    blocks = [json.loads(b) for b in re.findall(r"```json\n(.*?)```", api_md, re.DOTALL)]
    for block, schema_name in ((blocks[0], "Job"), (blocks[1], "Problem")):
        validator = jsonschema.Draft202012Validator(doc["components"]["schemas"][schema_name], resolver=resolver)
        for error in validator.iter_errors(block):
            fail(f"docs/api.md {schema_name} example: {error.message}")

    problem_slugs = {p["slug"] for p in doc.get("x-problem-types", [])}
    md_slugs = set(re.findall(r"`([a-z]+(?:-[a-z]+)*)`", api_md.split("## Errors", 1)[1].split("##", 1)[0]))
    for slug in sorted(problem_slugs - md_slugs):
        fail(f"problem type {slug} is not in the error table of docs/api.md")
    print(f"{len(in_doc)} operations, {len(doc['components']['schemas'])} schemas, {len(problem_slugs)} problem types")
    return doc


class NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kwargs):
        return None


def live_checks(doc, server, job, source):
    opener = urllib.request.build_opener(NoRedirect)
    scenario = json.loads((source / "schemas/scenario.schema.json").read_text())
    # jsonschema resolves the $ref of #/components/schemas/Scenario against the scope "/": both names lead there.
    resolver = jsonschema.RefResolver("", doc, store={"scenario.schema.json": scenario, "/scenario.schema.json": scenario})
    for method, path, _, op in operations(doc):
        url = server + path.replace("{id}", job).replace("{file}", "snapshots.xmf").replace("{n}", "0")
        body = b"{}" if method == "POST" else None
        request = urllib.request.Request(url, data=body, method=method,
                                         headers={"Content-Type": "application/json"} if body else {})
        try:
            with opener.open(request, timeout=30) as answer:
                status, media, body = answer.status, answer.headers.get_content_type(), answer.read()
        except urllib.error.HTTPError as err:
            status, media, body = err.code, err.headers.get_content_type(), err.read()
        listed = op["responses"].get(str(status))
        if listed is None:
            fail(f"{method} {path}: server answered {status}, not among {sorted(op['responses'])}")
            continue
        if "$ref" in listed:
            listed = resolve_pointer(doc, listed["$ref"].lstrip("#"))
        content = listed.get("content")
        if content and method != "HEAD" and media not in content:
            fail(f"{method} {path}: {status} came as {media}, the document says {sorted(content)}")
        elif content and media.endswith("json") and body:
            # The answer follows the schema the document gives for it.
            schema = content[media]["schema"]
            for error in jsonschema.Draft202012Validator(schema, resolver=resolver).iter_errors(json.loads(body)):
                fail(f"{method} {path}: {status} answer at /{'/'.join(map(str, error.path))}: {error.message}")
        print(f"{method:6} {path:40} {status} {media}")


def main(argv):
    source = pathlib.Path(argv[1])
    doc = static_checks(source)
    if "--server" in argv:
        live_checks(doc, argv[argv.index("--server") + 1].rstrip("/"), argv[argv.index("--job") + 1], source)
    if failures:
        print(f"{len(failures)} problems")
        return 1
    print("openapi.json: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
