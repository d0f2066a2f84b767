#!/usr/bin/env python3
"""Compares the fields of two cases at one time: cell values and every patch's values.

    compare_fields.py <case> <reference case> <time> <relative tolerance> <field>...

For each field the largest difference over cells and boundary faces, divided by the largest
magnitude in the reference, must be below the tolerance. Prints one line per field.
"""
import re
import sys

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def values(block):
    """The numbers of a `uniform x`, `uniform (x y z)` or `nonuniform List<T> N (...)` value."""
    block = block.strip()
    if block.startswith("uniform"):
        return [float(x) for x in re.findall(NUMBER, block[len("uniform"):])], True
    m = re.match(r"nonuniform\s+List<\w+>\s*(\d+)\s*\(", block)
    if not m:
        raise ValueError("cannot read values: " + block[:60])
    return [float(x) for x in re.findall(NUMBER, block[m.end():])], False


def read_field(path):
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    fields = {}
    m = re.search(r"internalField\s+(.*?);\s*\n\s*boundaryField", text, re.S)
    fields["internalField"] = values(m.group(1))
    # Each patch's `value` entry alone (a patch may hold other entries after it, e.g. gradient).
    for pm in re.finditer(r"(\w+)\s*\{([^{}]*)\}", text[m.end():], re.S):
        vm = re.search(r"\bvalue\s+(uniform\s+[^;]*|nonuniform\s+List<\w+>\s*\d+\s*\(.*?\)\s*)\s*;", pm.group(2), re.S)
        if vm:
            fields[pm.group(1)] = values(vm.group(1))
    return fields


def main():
    case, ref, time, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    ok = True
    for name in sys.argv[5:]:
        a = read_field(f"{case}/{time}/{name}")
        b = read_field(f"{ref}/{time}/{name}")
        scale = max(max((abs(x) for x in v), default=0.0) for v, _ in b.values()) or 1.0
        worst, where = 0.0, ""
        for key, (vb, uniform_b) in b.items():
            if key not in a:
                print(f"FAIL: {name}: no {key} in {case}")
                ok = False
                continue
            va, uniform_a = a[key]
            if uniform_a != uniform_b and len(va) != len(vb):
                # uniform on one side, a list on the other: compare element-wise against the uniform value
                short, long_ = (va, vb) if uniform_a else (vb, va)
                n = len(short)
                va, vb = (short * (len(long_) // n), long_) if uniform_a else (long_, short * (len(long_) // n))
            if len(va) != len(vb):
                print(f"FAIL: {name}: {key} has {len(va)} numbers against {len(vb)}")
                ok = False
                continue
            d = max((abs(x - y) for x, y in zip(va, vb)), default=0.0)
            if d > worst:
                worst, where = d, key
        rel = worst / scale
        status = "ok" if rel <= tol else "FAIL"
        print(f"{status}: {name} at t = {time}: largest difference {worst:.3e} ({rel:.3e} of max |{name}|{', in ' + where if where else ''}), tolerance {tol:g}")
        ok = ok and rel <= tol
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
