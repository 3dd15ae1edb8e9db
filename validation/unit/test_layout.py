"""The source tree's layers, as the README's layout states them:

- src/core (the law, the cohesion laws, the coefficient readers, the
  scheduler and its grid) is cloud-free: every header it includes is its own
  or one of OpenFOAM's primitives (src/OpenFOAM, src/OSspecific);
- the layers include downwards only (core <- mesh <- submodels,
  functionObjects <- parcels <- applications), and no two groups of src/ (src/core/<group>,
  src/submodels/Kinematic/<family>, ...) include each other, directly or
  round a cycle;
- the family's submodels are registered in one file, src/parcels;
- the applications' sources stay out of the library's lnInclude;
- every folder of the layers' groups is on the README's map.
"""
import os
import re

import pytest

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SRC = os.path.join(TOP, "src")
OPENFOAM_SRC = os.path.join(TOP, ".openfoam", "noLink", "OpenFOAM-v1912", "src")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)

# Rank of each layer: an include may only name a header of the same or a
# lower rank
RANKS = {"core": 0, "mesh": 1, "submodels": 2, "functionObjects": 2, "parcels": 3,
         "noLink": 4}


def sources(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d != "Make" and not d.startswith("linux64"))
        for name in sorted(files):
            if name.endswith((".C", ".H")):
                yield os.path.join(folder, name)


def project_headers():
    """Header name -> its file, for every header of src/ (the names that
    lnInclude makes flat must be unique)."""
    headers = {}
    for path in sources(SRC):
        name = os.path.basename(path)
        assert name not in headers, "two files named %s: %s and %s" % (
            name, os.path.relpath(headers.get(name, ""), TOP), os.path.relpath(path, TOP))
        headers[name] = path
    return headers


def includes(path):
    with open(path) as f:
        return INCLUDE.findall(f.read())


def layer(path):
    return os.path.relpath(path, SRC).split(os.sep)[0]


def group(path):
    """The folder a file belongs to on the README's map: src/core/<group>,
    src/mesh/<group>, src/submodels/Kinematic/<family>, ... (a cycle between
    two classes of one group is the group's own affair)."""
    parts = os.path.relpath(os.path.dirname(path), SRC).split(os.sep)
    depth = {"submodels": 3, "parcels": 1}.get(parts[0], 2)
    return os.sep.join(parts[:depth])


def test_core_includes_only_itself_and_openfoams_primitives():
    primitives = set()
    for lib in ("OpenFOAM", os.path.join("OSspecific", "POSIX")):
        lnInclude = os.path.join(OPENFOAM_SRC, lib, "lnInclude")
        assert os.path.isdir(lnInclude), "no %s: run scripts/setup.sh" % lnInclude
        primitives.update(os.listdir(lnInclude))
    headers = project_headers()
    bad = []
    for path in sources(os.path.join(SRC, "core")):
        for inc in includes(path):
            own = headers.get(inc)
            if own is not None and layer(own) == "core":
                continue
            if own is None and inc in primitives:
                continue
            bad.append("%s includes %s" % (os.path.relpath(path, TOP), inc))
    assert not bad, "src/core must stay cloud-free:\n" + "\n".join(bad)


def test_layers_include_downwards_and_folders_have_no_cycle():
    headers = project_headers()
    up = []
    graph = {}
    for path in sources(SRC):
        here = group(path)
        for inc in includes(path):
            target = headers.get(inc)
            if target is None:
                continue
            if RANKS[layer(target)] > RANKS[layer(path)]:
                up.append("%s includes %s" % (os.path.relpath(path, TOP),
                                              os.path.relpath(target, TOP)))
            there = group(target)
            if there != here:
                graph.setdefault(here, set()).add(there)
    assert not up, "includes against the layers:\n" + "\n".join(up)

    # Depth-first search for a cycle among the folders
    state = {}

    def visit(node, trail):
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                cycle = trail[trail.index(nxt):] + [nxt]
                pytest.fail("folders that include each other: "
                            + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt, trail + [nxt])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])


def test_one_registration_file():
    macro = re.compile(r"^\s*make\w+Type\s*\(", re.M)
    registering = []
    for path in sources(SRC):
        with open(path) as f:
            if macro.search(f.read()):
                registering.append(os.path.relpath(path, TOP))
    assert registering == ["src/parcels/makeCohesiveHardSphereModels.C"]


def test_applications_stay_out_of_lnInclude():
    apps = {os.path.basename(p) for p in sources(os.path.join(SRC, "noLink"))}
    assert "cohesiveCollide.C" in apps
    lnInclude = os.path.join(TOP, "lnInclude")
    assert os.path.isdir(lnInclude), "no lnInclude: run scripts/setup.sh"
    linked = set(os.listdir(lnInclude))
    assert not apps & linked, "applications' sources in lnInclude: %s" % sorted(apps & linked)
    library = {os.path.basename(p) for p in sources(SRC)} - apps
    assert library <= linked, "library sources not linked: %s" % sorted(library - linked)


def test_readme_maps_every_group():
    with open(os.path.join(TOP, "README.md")) as f:
        text = f.read()
    layout = text[text.index("## Layout"):]
    layout = layout[:layout.find("\n## ", 1)]
    groups = []
    for parent in (SRC, os.path.join(SRC, "core"), os.path.join(SRC, "core", "scheduler"),
                   os.path.join(SRC, "submodels", "Kinematic")):
        groups += [d for d in sorted(os.listdir(parent))
                   if os.path.isdir(os.path.join(parent, d))]
    missing = [g for g in groups if g + "/" not in layout and g not in layout]
    assert not missing, "folders of src/ missing from the README's layout: %s" % missing
