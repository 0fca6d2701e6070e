#!/usr/bin/env python3
"""Checks the structural rules of docs/architecture.md §2 on the source tree (ctest
`architecture_rules`): one include root, physics cores free of DDS/yaml-cpp/CLI/logging and of
other layers, one namespace per folder. Prints every violation as FILE:LINE: rule; exit 1 if any.

    check_architecture.py [REPO_ROOT]
"""
import os
import re
import subprocess
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
try:
    listed = subprocess.run(["git", "-C", root, "ls-files", "*.cpp", "*.hpp"], capture_output=True,
                            text=True)
    files = listed.stdout.split() if listed.returncode == 0 else []
except OSError:  # no git on this machine
    files = []
if not files:  # not a git checkout (a source tarball, an export): walk the tree
    for dp, dn, fn in os.walk(root):
        rel = os.path.relpath(dp, root)
        dn[:] = [d for d in dn if not d.startswith(".") and not d.startswith("build")]
        if rel.startswith("build"):
            continue
        files += [os.path.normpath(os.path.join(rel, f)) for f in fn if f.endswith((".cpp", ".hpp"))]

# Folders with their own include root and namespace on purpose (docs/architecture.md §2).
OWN_ROOT = ("simple_dynamics_node/", "openfoam_fluid_node/foam/")
CORES = ("common/core/", "coupler_node/core/", "fluid_node/core/", "dynamics_node/core/")
FORBIDDEN_IN_CORE = re.compile(r"^<(fastdds|fastrtps|fastcdr|yaml-cpp|CLI|spdlog)/")
# Generated into the build folder: the IDL types, and the contact table's source digest
# (dynamics_node/core/CMakeLists.txt).
GENERATED = re.compile(r"^(Railcosim\w*\.h|dynamics_node/core/contact/ContactSourcesDigest\.hpp)$")

def expected_namespace(path):
    parts = path.split("/")
    if parts[0] == "common":
        return "railcosim::" + parts[1]
    nodes = {"coupler_node": "coupler", "fluid_node": "fluid", "openfoam_fluid_node": "openfoam",
             "dynamics_node": "dynamics"}
    if parts[0] in nodes:
        sub = parts[2] if parts[0] == "dynamics_node" and parts[1] == "core" else parts[1]
        return "railcosim::%s::%s" % (nodes[parts[0]], sub)
    return {"monitor": "railcosim::monitor", "conformance": "railcosim::conformance",
            "examples": "railcosim::verification"}.get(parts[0])

def declared_namespaces(text):
    """The namespaces the file opens at top level (nested "namespace a { namespace b {" joined)."""
    found, names = [], []
    for line in text.splitlines():
        m = re.match(r"^namespace ([\w:]+) \{", line)
        if m:
            names.append(m.group(1))
            continue
        if names:
            found.append("::".join(names))
            names = []
    return found

violations = []
for f in files:
    if f.startswith(OWN_ROOT) or "/" not in f:
        continue
    text = open(os.path.join(root, f), encoding="utf-8", errors="replace").read()
    own_node = f.split("/")[0] + "/core/"
    for n, line in enumerate(text.splitlines(), 1):
        m = re.match(r'^\s*#include\s+([<"])([^">]+)[">]', line)
        if not m:
            continue
        quoted, inc = m.group(1) == '"', m.group(2)
        if quoted and not GENERATED.match(inc) and not os.path.isfile(os.path.join(root, inc)):
            violations.append("%s:%d: include \"%s\" is not a path from the project root" % (f, n, inc))
        if f.startswith(CORES):
            if not quoted and FORBIDDEN_IN_CORE.match("<" + inc):
                violations.append("%s:%d: a physics core includes <%s>" % (f, n, inc))
            if quoted and not (inc.startswith("common/core/") or inc.startswith(own_node)):
                violations.append("%s:%d: a physics core includes \"%s\" (only common/core and its own core)" % (f, n, inc))
    is_test = "/tests/" in f or f.startswith("tests/")
    if is_test or os.path.basename(f) == "main.cpp" or f.startswith(("bench/", "tests/")):
        continue
    want = expected_namespace(f)
    got = declared_namespaces(text)  # forward declarations may open other namespaces too
    if want and got and not any(g == want or g.startswith(want + "::") for g in got):
        violations.append("%s:1: namespace %s, the folder's is %s" % (f, ", ".join(got), want))

for v in violations:
    print(v)
print("%d files checked, %d violations" % (len(files), len(violations)))
sys.exit(1 if violations else 0)
