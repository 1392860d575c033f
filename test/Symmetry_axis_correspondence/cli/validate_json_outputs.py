#!/usr/bin/env python3
"""Validates every JSON file that the symaxis program wrote under DIR against its schema in
doc/Symmetry_axis_correspondence/schemas/ (summary.json, axes.json, alignment.json, eval.json,
quality.json),
and the facts a schema cannot say: counts agree with their lists, the kept method has one name.
Fails when a kind of file given with --require is not found at all, and when a schema accepts
a copy of a file without its format_version or with an unknown field.

usage: validate_json_outputs.py SCHEMA_DIR DIR [--require summary,axes,alignment,eval,quality]
"""
import json
import os
import pathlib
import sys

try:
    import jsonschema
except ImportError:
    print("skipped: no python3 module jsonschema (Debian's python3-jsonschema)")
    sys.exit(0)


def main():
    schema_dir, root = sys.argv[1], sys.argv[2]
    required = []
    if "--require" in sys.argv:
        required = sys.argv[sys.argv.index("--require") + 1].split(",")
    kinds = ("summary", "axes", "alignment", "eval", "quality")
    validators = {}
    for k in kinds:
        schema = json.load(open(os.path.join(schema_dir, k + ".schema.json")))
        jsonschema.Draft7Validator.check_schema(schema)
        # references to another schema of the folder ("summary.schema.json#/definitions/...")
        resolver = jsonschema.RefResolver(pathlib.Path(os.path.abspath(schema_dir)).as_uri() + "/", schema)
        validators[k] = jsonschema.Draft7Validator(schema, resolver=resolver)
    problems, seen = [], {k: 0 for k in kinds}
    for folder, _, files in os.walk(root):
        for name in files:
            kind = name[:-5] if name.endswith(".json") else None
            if kind not in validators:
                continue
            path = os.path.join(folder, name)
            seen[kind] += 1
            try:
                data = json.load(open(path))
            except ValueError as e:
                problems.append("%s: not JSON: %s" % (path, e))
                continue
            for e in validators[kind].iter_errors(data):
                problems.append("%s: %s at %s" % (path, e.message, "/".join(map(str, e.absolute_path))))
            # the schema must reject a copy without its version, or with an unknown field
            for broken in (dict((k, v) for k, v in data.items() if k != "format_version"),
                           dict(data, unknown_field=1)):
                if validators[kind].is_valid(broken):
                    problems.append("%s: the schema accepts a broken copy" % path)
            if kind == "summary":
                for lst in ("axis_correspondences", "feature_correspondences"):
                    if lst in data and data.get("number_of_" + lst) != len(data[lst]):
                        problems.append("%s: number_of_%s %r for a list of %d" % (path, lst, data.get("number_of_" + lst), len(data[lst])))
                if data.get("map_method") != data.get("method"):
                    problems.append("%s: method %r, map_method %r" % (path, data.get("method"), data.get("map_method")))
                n = [data.get("source_vertices"), data.get("target_vertices")]
                for s, t in data.get("axis_correspondences", []):
                    if not (s < n[0] and t < n[1]):
                        problems.append("%s: axis correspondence [%d, %d] outside the meshes" % (path, s, t))
                        break
    for k in required:
        if seen.get(k, 0) == 0:
            problems.append("no %s.json under %s" % (k, root))
    if problems:
        sys.exit("\n".join(problems))
    print("validated " + ", ".join("%d %s.json" % (seen[k], k) for k in kinds))


if __name__ == "__main__":
    main()
