"""Compare the tables of two validation reports cell by cell.

    python3 scripts/validation/compare_reports.py COMMITTED.md RERUN.md

RERUN.md is a report drawn from a subset of the committed report's runs, rerun now
(`scripts/validate --only KEYS --report DIR`). Every table cell that the rerun fills
(not '–', not 'not run') must read exactly as in the committed report: a number in the
report that is not what its run gives fails. Columns of wall time or throughput (machine
dependent) and the *Cost and runs* section are skipped. Exit 1 on a mismatch, 2 if the
rerun filled no cell.
"""

import re
import sys

SKIP_SECTIONS = ("Cost and runs",)
SKIP_COLUMNS = re.compile(r"wall|throughput|p-steps", re.I)
EMPTY = ("", "–", "-")


def tables(path):
    """{(section, first cell, k-th such row): (header cells, row cells)}."""
    out, section, header, seen = {}, "", None, {}
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            line = line.rstrip("\n")
            if line.startswith("#"):
                section, header = line.lstrip("#").strip(), None
                continue
            if not line.startswith("|"):
                header = None
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if header is None:
                header = cells
                continue
            if set("".join(cells)) <= set("-: "):
                continue
            # a row is named by its first cell, plus its mode where the table has a mode column
            # (the same target or spacing appears once per mode), plus the metric in the
            # scheme table (one row per test and metric)
            name = " | ".join(cells[:2]) if section.startswith("The seed's scheme") else cells[0]
            lower = [h.lower() for h in header]
            if "mode" in lower and lower.index("mode") < len(cells):
                name += " | " + cells[lower.index("mode")]
            key = (section, name)
            n = seen.get(key, 0)
            seen[key] = n + 1
            out[key + (n,)] = (header, cells)
    return out


def main(argv):
    committed, rerun = tables(argv[1]), tables(argv[2])
    checked, bad = 0, 0
    for key, (header, cells) in rerun.items():
        if key[0].startswith(SKIP_SECTIONS):
            continue
        if key not in committed:
            continue
        _h, ref_cells = committed[key]
        for k, cell in enumerate(cells):
            name = header[k] if k < len(header) else ""
            if k == 0 or cell in EMPTY or "not run" in cell or SKIP_COLUMNS.search(name):
                continue
            if not re.search(r"\d", cell):
                continue
            checked += 1
            if k >= len(ref_cells) or ref_cells[k] != cell:
                bad += 1
                print("MISMATCH [%s] %s / %s: report says %r, the run gives %r" % (
                    key[0], key[1], name, ref_cells[k] if k < len(ref_cells) else None, cell))
    print("%d cells compared, %d differ" % (checked, bad))
    if checked == 0:
        return 2
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
