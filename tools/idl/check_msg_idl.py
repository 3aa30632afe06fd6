#!/usr/bin/python3
"""Proves that vtt's wire IDL agrees field for field with the ROS 2 .msg definitions.

For every type pkg/msg/T given, Debian's `rosidl translate --to idl` turns the .msg file
(idl/vtt_msgs/msg/T.msg for vtt's own package, idl/ros2_reference/pkg/msg/T.msg for the
standard ones) into ROS 2's reference IDL; rosidl_parser reads both that and our
idl/pkg/msg/T.idl, and the members are compared in order: names, types, string bounds, array
sizes, sequence bounds. Our IDL is in the DDS form (module dds_, name suffix _), which is
normalised away; it must also be @final with no @key member.

usage: check_msg_idl.py --idl-root IDL_DIR --out SCRATCH_DIR [--self-test] TYPE [TYPE ...]
Exit status 0 when everything agrees, 1 with one line per difference otherwise.
"""
import argparse
import pathlib
import re
import shutil
import subprocess
import sys

from rosidl_parser import definition as d
from rosidl_parser.parser import parse_idl_string


def describe(t, ours):
    """Canonical text of a member type; `ours` strips the DDS naming (dds_ module, _ suffix)."""
    if isinstance(t, d.BasicType):
        return t.typename
    if isinstance(t, d.NamespacedType):
        ns = [n for n in t.namespaces if not (ours and n == "dds_")]
        name = t.name[:-1] if ours and t.name.endswith("_") else t.name
        return "::".join(ns + [name])
    if isinstance(t, d.BoundedString):
        return f"string<{t.maximum_size}>"
    if isinstance(t, d.UnboundedString):
        return "string"
    if isinstance(t, d.BoundedWString):
        return f"wstring<{t.maximum_size}>"
    if isinstance(t, d.UnboundedWString):
        return "wstring"
    if isinstance(t, d.Array):
        return f"{describe(t.value_type, ours)}[{t.size}]"
    if isinstance(t, d.BoundedSequence):
        return f"sequence<{describe(t.value_type, ours)}, {t.maximum_size}>"
    if isinstance(t, d.UnboundedSequence):
        return f"sequence<{describe(t.value_type, ours)}>"
    raise ValueError(f"unsupported IDL type {t!r}")


def parse(text):
    """rosidl_parser reads IDL but not include guards: drop #ifndef/#define/#endif lines."""
    clean = "\n".join(
        line for line in text.splitlines()
        if not re.match(r"\s*#\s*(ifndef|define|endif)\b", line))
    return parse_idl_string(clean).get_elements_of_type(d.Message)


def annotation_names(annotatable):
    return {a.name for a in getattr(annotatable, "annotations", [])}


def compare(type_name, reference_idl, our_idl):
    """Differences between the reference IDL text and ours for pkg/msg/T, as lines."""
    pkg, _, name = type_name.split("/")
    problems = []
    ref = [m for m in parse(reference_idl) if m.structure.namespaced_type.name == name]
    ours = [m for m in parse(our_idl) if m.structure.namespaced_type.name == name + "_"]
    if len(ref) != 1 or len(ours) != 1:
        return [f"{type_name}: expected one struct {name} in the reference and one {name}_ in "
                f"ours, found {len(ref)} and {len(ours)}"]
    ref, ours = ref[0].structure, ours[0].structure
    if ours.namespaced_type.namespaces != [pkg, "msg", "dds_"]:
        problems.append(f"{type_name}: our struct is in {ours.namespaced_type.namespaces}, "
                        f"expected {[pkg, 'msg', 'dds_']}")
    if "final" not in annotation_names(ours):
        problems.append(f"{type_name}: our struct is not @final")
    ref_members = [(m.name, describe(m.type, ours=False)) for m in ref.members]
    our_members = [(m.name, describe(m.type, ours=True)) for m in ours.members]
    for m in ours.members:
        if "key" in annotation_names(m):
            problems.append(f"{type_name}.{m.name}: @key (ROS 2 topics are keyless)")
    for i in range(max(len(ref_members), len(our_members))):
        r = ref_members[i] if i < len(ref_members) else ("<none>", "")
        o = our_members[i] if i < len(our_members) else ("<none>", "")
        if r != o:
            problems.append(f"{type_name} member {i}: .msg has '{r[1]} {r[0]}', "
                            f"IDL has '{o[1]} {o[0]}'")
    return problems


def msg_file(idl_root, type_name):
    pkg, _, name = type_name.split("/")
    if pkg == "vtt_msgs":
        return idl_root / pkg / "msg" / f"{name}.msg"
    return idl_root / "ros2_reference" / pkg / "msg" / f"{name}.msg"


def translate(idl_root, out, types):
    """Runs `rosidl translate --to idl` once per package; returns {type: reference IDL text}."""
    rosidl = shutil.which("rosidl")
    if rosidl is None:
        sys.exit("check_msg_idl: 'rosidl' not found (Debian package rosidl-tools; run tools/setup)")
    by_pkg = {}
    for t in types:
        by_pkg.setdefault(t.split("/")[0], []).append(t)
    result = {}
    for pkg, pkg_types in by_pkg.items():
        target = out / pkg
        shutil.rmtree(target, ignore_errors=True)
        specs = []
        for t in pkg_types:
            path = msg_file(idl_root, t)
            if not path.exists():
                sys.exit(f"check_msg_idl: no .msg for {t}: {path} does not exist")
            specs.append(f"{path.parent.parent}:msg/{path.name}")
        cmd = [sys.executable, rosidl, "translate", "--to", "idl", "-o", str(target), pkg] + specs
        run = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if run.returncode != 0:
            sys.exit(f"check_msg_idl: rosidl translate failed for {pkg}:\n{run.stderr}")
        for t in pkg_types:
            produced = target / "msg" / (t.split("/")[2] + ".idl")
            if not produced.exists():
                sys.exit(f"check_msg_idl: rosidl translate wrote no {produced}")
            result[t] = produced.read_text()
    return result


def check_package_listing(idl_root, types):
    """Every vtt_msgs .msg has a wire IDL in the list, and every vtt_msgs type has a .msg."""
    listed = {t.split("/")[2] for t in types if t.startswith("vtt_msgs/")}
    on_disk = {p.stem for p in (idl_root / "vtt_msgs" / "msg").glob("*.msg")}
    return ([f"vtt_msgs/msg/{n}.msg has no wire IDL in the build's type list"
             for n in sorted(on_disk - listed)] +
            [f"vtt_msgs/msg/{n} has a wire IDL but no .msg" for n in sorted(listed - on_disk)])


def self_test(reference):
    """The comparison must notice each kind of difference (so the real check can fail)."""
    pose = reference["geometry_msgs/msg/Pose"]
    ours_ok = ('module geometry_msgs { module msg { module dds_ { @final struct Pose_ {'
               ' geometry_msgs::msg::dds_::Point_ position;'
               ' geometry_msgs::msg::dds_::Quaternion_ orientation; }; }; }; };')
    assert compare("geometry_msgs/msg/Pose", pose, ours_ok) == [], "a correct IDL was rejected"
    mutants = {
        "swapped": ours_ok.replace("Point_ position", "Quaternion_ position", 1),
        "renamed": ours_ok.replace("orientation", "orient"),
        "not final": ours_ok.replace("@final ", ""),
        "no dds_": ours_ok.replace("module dds_ { ", "").replace("}; }; }; };", "}; }; };"),
        "extra": ours_ok.replace("orientation; }", "orientation; double x; }"),
    }
    for what, text in mutants.items():
        assert compare("geometry_msgs/msg/Pose", pose, text), f"'{what}' was not detected"
    gid = reference["rmw_dds_common/msg/Gid"]
    wrong_size = ('module rmw_dds_common { module msg { module dds_ { @final struct Gid_ {'
                  ' uint8 data[24]; }; }; }; };')  # the Humble layout
    assert compare("rmw_dds_common/msg/Gid", gid, wrong_size), "array size not checked"
    print(f"check_msg_idl self-test: {len(mutants) + 1} mutants detected, the correct IDL "
          "accepted")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--idl-root", required=True, type=pathlib.Path,
                        help="the repository's idl/ folder")
    parser.add_argument("--out", required=True, type=pathlib.Path,
                        help="scratch folder for rosidl's output")
    parser.add_argument("--self-test", action="store_true",
                        help="check that the comparison detects deliberate differences")
    parser.add_argument("types", nargs="+", help="pkg/msg/Type names")
    args = parser.parse_args()
    reference = translate(args.idl_root, args.out, args.types)
    if args.self_test:
        self_test(reference)
        return 0
    problems = check_package_listing(args.idl_root, args.types)
    members = 0
    for t in args.types:
        ours = (args.idl_root / f"{t}.idl").read_text()
        problems += compare(t, reference[t], ours)
        members += len(parse(ours)[-1].structure.members)
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"check_msg_idl: {len(args.types)} types, {members} members agree with rosidl")
    return 0


if __name__ == "__main__":
    sys.exit(main())
