#!/usr/bin/env python3
"""Transcribes the paper's Tables 1, 2 and 4 from its markdown copy into vectors/ (run once;
the JSON files are the golden files the tests compare with; they change only by running this).

Usage: scripts/transcribe-tables.py PAPER.md   (a markdown copy of the paper; not shipped here)

Corrections, both from the paper's results:
 - Table 1, time 5, W0-D: the copy prints v001 v101 v201 v301, which contradicts equation 12
   ((0 + 0 + 1) mod 4 puts v001 in bank 1); the row follows equation 12: v301 v001 v101 v201.
 - Table 2: "i" in the copy is a garbled 1 (resampling positions "i00" = 100); the sheared
   positions' "t" superscripts are the dagger of the paper ("0^t" = 0 dagger).
"""
import json, os, re, sys

here = os.path.dirname(os.path.abspath(__file__))
if len(sys.argv) != 2:
    sys.exit("usage: scripts/transcribe-tables.py PAPER.md (a markdown copy of the paper)")
paper = sys.argv[1]
text = open(paper, encoding="utf-8").read()

def rows_between(start, end):
    a = text.index(start)
    b = text.index(end, a)
    return [l for l in text[a:b].splitlines() if "\t" in l]

# Table 1
out, time = [], None
for line in rows_between("Table 1 Snapshots", "Table 2 Snapshots"):
    cells = line.split("\t")
    if cells[0].strip().isdigit():
        time = int(cells[0])
    if "W_" not in cells[1]:
        continue
    loc = re.sub(r"\$W_(\d) - ([A-Za-z,\s]+)\$", lambda m: "W%s-%s" % (m.group(1), m.group(2).strip()), cells[1].strip())
    for pipe, c in enumerate(cells[2:6]):
        vals = re.findall(r"v_\{(\d{3})\}|(?<![\w{])(0)(?![\w}])|(-)", c)
        v = ["v" + a if a else (b or d) for a, b, d in vals]
        out.append({"time": time, "location": loc, "pipe": pipe, "value": v})
for e in out:
    if e["time"] == 5 and e["location"] == "W0-D":
        e["value"] = [["v301", "v001", "v101", "v201"][e["pipe"]]]
json.dump(out, open(os.path.join(here, "../vectors/table1/expected.json"), "w"), indent=1)

# Table 2
out, time = [], None
for line in rows_between("Table 2 Snapshots", "## 5. Proposed"):
    cells = line.split("\t")
    if cells[0].strip().isdigit():
        time = int(cells[0])
    if len(cells) < 3 or "W_" not in cells[1]:
        continue
    loc = re.sub(r"\$W_(\d) - ([A-Za-z,\s]+)\$", lambda m: "W%s-%s" % (m.group(1), m.group(2).replace(" ", "").strip()), cells[1].strip())
    for pipe in range(4):
        r, s = cells[2 + 2 * pipe].strip(), cells[3 + 2 * pipe].strip()
        if r == "-":
            v = ["-", "-"]
        else:
            r = re.sub(r"[()$\s]", "", r).replace("i", "1")
            s = "".join(d + "\u2020" for d in re.findall(r"(\d)\^t", s))
            v = [r, s]
        out.append({"time": time, "location": loc, "pipe": pipe, "value": v})
json.dump(out, open(os.path.join(here, "../vectors/table2/expected.json"), "w"), indent=1, ensure_ascii=False)

# Table 4
out = []
nps = [2, 4, 8, 16, 32, 64]
for line in rows_between("Table 4 Maximum", "## 6.2"):
    cells = line.split("\t")
    if cells[0].strip().isdigit() and len(cells) == 7:
        for np_, v in zip(nps, cells[1:]):
            out.append({"frames_per_s": int(cells[0]), "Np": np_, "Vmax": int(v)})
json.dump(out, open(os.path.join(here, "../vectors/table4/expected.json"), "w"), indent=1)
print("wrote vectors/table1, table2, table4 expected.json")
