"""Joins single-member CDL texts (ncdump of files with the same layout) into
one ensemble CDL: a leading realization dimension (CF standard_name
realization) on uo and vo, the members' values one after another.
Usage: ensemble_cdl.py MEMBER.cdl... > ENSEMBLE.cdl (then ncgen -o FILE)."""
import re
import sys


def split(text):
    head, data = text.split("\ndata:\n", 1)
    values = {}
    for match in re.finditer(r"\n\s*(\w+)\s*=\s*(.*?);", "\n" + data, re.S):
        values[match.group(1)] = match.group(2).strip()
    return head, values


members = [split(open(path).read()) for path in sys.argv[1:]]
head, first = members[0]
head = re.sub(r"time = UNLIMITED ; // \((\d+) currently\)", r"time = \1 ;", head)
head = head.replace("dimensions:\n", "dimensions:\n\trealization = %d ;\n" % len(members), 1)
head = head.replace("variables:\n", 'variables:\n\tint realization(realization) ;\n\t\trealization:standard_name = "realization" ;\n', 1)
for name in ("uo", "vo"):
    head = head.replace("float %s(time," % name, "float %s(realization, time," % name)
print(head)
print("data:\n")
print(" realization = %s ;\n" % ", ".join(str(k) for k in range(len(members))))
for name, value in first.items():
    if name in ("uo", "vo"):
        value = ",\n    ".join(m[1][name] for m in members)
    print(" %s = %s ;\n" % (name, value))
print("}")
