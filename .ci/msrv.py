#!/usr/bin/env python3
"""Checks that the workspace's `rust-version` is true for the locked dependency tree.

The declared minimum must be at least the highest `rust-version` any locked package declares
(`cargo metadata --locked`); a dependency update that raises it fails here, with the fix.
"""
import json
import re
import subprocess
import sys


def key(v):
    parts = [int(x) for x in v.split(".")]
    return tuple(parts + [0] * (3 - len(parts)))


meta = json.loads(
    subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--locked"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
)
members = set(meta["workspace_members"])
declared = {p["rust_version"] for p in meta["packages"] if p["id"] in members}
if len(declared) != 1 or None in declared:
    sys.exit(f"msrv: every workspace member must inherit one rust-version, found {declared}")
declared = declared.pop()
deps = [(p["rust_version"], p["name"]) for p in meta["packages"] if p.get("rust_version")]
need, who = max(deps, key=lambda t: key(t[0]))
if key(declared) < key(need):
    sys.exit(
        f"msrv: Cargo.toml says rust-version = \"{declared}\" but the locked {who} needs "
        f"{need}; set [workspace.package] rust-version = \"{need}\""
    )
print(f"msrv: rust-version {declared} >= {need} (highest of the locked tree: {who})")
