#!/usr/bin/env python3
"""Write docs/results.md (and the README's short accuracy table) from the
benchmarks' own output, so no figure in either is typed by hand.

  python3 tests/bench/write_results.py --bench build/host/tests/bench/stridecam-bench
  python3 tests/bench/write_results.py --from DIR     # DIR/seg.txt, tracking.txt, analysis.txt

With --set NAME (repeatable, e.g. --set dev --set holdout) every benchmark
runs with `--set NAME`, and files are read as seg-NAME.txt etc.; each set gets
its own sections and its own column in the README's table. Without --set the
benchmarks run over the generator's fixed scenarios (`--scenario all`). A missing output file is
reported in results.md and skipped, not an error.

The parsers read the lines the benchmarks print (tests/bench/*_report.cpp,
tracking_bench_score.cpp, analysis_bench.cpp); scenario names and columns come
from the output itself, so new scenarios or sets need no change here.
Python 3 standard library only.
"""

import argparse
import os
import re
import subprocess
import sys

BENCHES = [  # (name, file stem, bench arguments)
    ("segmentation", "seg", ["segmentation"]),
    ("tracking", "tracking", ["tracking"]),
    ("analysis", "analysis", ["analysis"]),
]
PROGRESS_RE = re.compile(r"[a-z-]+ bench: rendering \S+ \.\.\.\n")
BEGIN = "<!-- results:begin -->"
END = "<!-- results:end -->"


def final_line(lines, key):
    """The benchmark's machine-readable last line: 'key a=1 b=2 ...'."""
    for line in reversed(lines):
        if line.startswith(key + " ") and "=" in line:
            return line
    return None


def key_values(line):
    return dict(kv.split("=", 1) for kv in line.split()[1:] if "=" in kv) if line else {}


def note_lines(scenarios):
    """Each scenario's notes as list items, after a blank line (none: nothing)."""
    lines = [f"- {s['name']}: {n}" for s in scenarios for n in s["notes"]]
    return [""] + lines if lines else []


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


# --- segmentation ---------------------------------------------------------

def parse_segmentation(text):
    lines = text.splitlines()
    header, rows, notes, tail = None, [], {}, []
    for line in lines:
        if header is None:
            if line.startswith("scenario") and "|" in line:
                header = [g.split() for g in line.split("|")]
            continue
        if line.startswith(" ") and rows:  # a note under the scenario above
            notes.setdefault(rows[-1][0], []).append(line.strip())
        elif "|" in line and line.strip():
            groups = line.split("|")
            cells = []
            for i, names in enumerate(header):
                values = groups[i].split() if i < len(groups) else []
                values += [""] * (len(names) - len(values))
                cells += values[: len(names)]
            rows.append(cells)
        elif line.strip():
            tail.append(line)
    names = [n for g in (header or []) for n in g]
    return {"columns": names, "rows": rows, "notes": notes, "tail": tail,
            "final": final_line(lines, "segmentation")}


def segmentation_md(seg):
    keep = [i for i, n in enumerate(seg["columns"])
            if any(r[i] not in ("", "-") for r in seg["rows"])]
    out = [table([seg["columns"][i] for i in keep],
                 [[r[i] if r[i] else "" for i in keep] for r in seg["rows"]])]
    if seg["notes"]:
        out.append("")
    for name, notes in seg["notes"].items():
        for n in notes:
            out.append(f"- {name}: {n}")
    return "\n".join(out)


# --- tracking -------------------------------------------------------------

SCEN_RE = re.compile(r"^scenario (\S+) \(([^)]*)\): (\d+) frames compared, valid ([\d.]+)%, "
                     r"facing (\w+) \(truth (\w+)\), model stature ([\d.]+) px")


def parse_tracking(text):
    lines = text.splitlines()
    scenarios, cur, columns = [], None, None
    for line in lines:
        m = SCEN_RE.match(line)
        if m:
            cur = {"name": m.group(1), "input": m.group(2), "frames": m.group(3),
                   "valid_pct": m.group(4), "facing": m.group(5), "facing_truth": m.group(6),
                   "stature_px": m.group(7), "angles": {}, "notes": []}
            scenarios.append(cur)
            continue
        if line.startswith("set "):  # the set's summary table: no scenario's notes
            cur = None
        if cur is None or not line.startswith("  "):
            continue
        words = line.split()
        if words[0] == "angle":
            columns = words[1:]
        elif words[0] == "swaps:":
            cur["swaps"] = words[1]
            m = re.search(r"identity wrong in ([\d.]+)%", line)
            cur["identity_pct"] = m.group(1) if m else ""
        elif words[0] == "fit:":
            m = re.search(r"spearman (-?[\d.]+)", line)
            cur["fit_rho"] = m.group(1) if m else ""
        elif words[0] == "cost:":
            nums = re.findall(r"([\d.]+) ns", line)
            cur["cost_ns"] = nums[-1] if nums else ""
        elif columns and len(words) == len(columns) + 1 and re.match(r"^-?[\d.]+$", words[1]):
            cur["angles"][words[0]] = dict(zip(columns, words[1:]))
        else:
            cur["notes"].append(line.strip())
    return {"scenarios": scenarios, "columns": columns or [],
            "final": final_line(lines, "tracking")}


def tracking_md(tr):
    sc = tr["scenarios"]
    out = [table(["scenario", "input", "frames", "valid %", "facing (truth)", "swap episodes",
                  "identity wrong %", "fit ρ", "frame ns"],
                 [[s["name"], s["input"], s["frames"], s["valid_pct"],
                   f'{s["facing"]} ({s["facing_truth"]})', s.get("swaps", ""),
                   s.get("identity_pct", ""), s.get("fit_rho", ""),
                   s.get("cost_ns", "")] for s in sc])]
    angles = []
    for s in sc:
        angles += [a for a in s["angles"] if a not in angles]
    for col, title in (("r", "Pearson r against the truth"),
                       ("rmse_deg", "RMSE, degrees (raw, as tracked)"),
                       ("smoothed_rmse", "RMSE, degrees, after analyze's smoothing spline"),
                       ("bias_deg", "bias, degrees")):
        if col not in tr["columns"]:
            continue
        out.append(f"\n{title}:\n")
        out.append(table(["angle"] + [s["name"] for s in sc],
                         [[a] + [s["angles"].get(a, {}).get(col, "") for s in sc]
                          for a in angles]))
    out += note_lines(sc)
    return "\n".join(out)


# --- analysis -------------------------------------------------------------

ANALYSIS_FIELDS = [  # (column, regex on the scenario line)
    ("events", r"events\s+(\d+/\s*\d+)"),
    ("MAE ms", r"MAE\s+([\d.]+) ms"),
    ("bias ms", r"\(bias ([+-][\d.]+)\)"),
    ("missed", r"missed (\d+)"),
    ("false", r"false (\d+)"),
    ("f %", r"\| f ([+-][\d.]+)%"),
    ("contact %", r"contact ([\d.]+)%"),
    ("flight %", r"flight ([\d.]+)%"),
    ("duty %", r"duty ([\d.]+)%"),
    ("L(given) %", r"L\(given\) ([\d.]+)%"),
    ("L(calibration) %", r"L\(calibration, [\d.]+ m/s\) ([\d.]+)%"),
    ("L(height) %", r"L\(height, [^)]*\) ([\d.]+)%"),
    ("joints raw deg", r"joint RMSE raw ([\d.]+) deg"),
    ("joints smoothed deg", r"smoothed ([\d.]+) deg"),
    ("roll deg", r"roll ([+-][\d.]+) deg"),
    ("roll truth deg", r"roll [+-][\d.]+ deg \(truth ([+-][\d.]+)\)"),
]
SUB_RE = re.compile(r"^\s+(foot strike|toe-off|live)\s+MAE\s+([\d.]+) ms.*?missed (\d+), false (\d+)")


def parse_analysis(text):
    lines = text.splitlines()
    scenarios, pending, input_line = [], {"sub": {}, "notes": []}, None
    for line in lines:
        if line.startswith("input:"):
            input_line = line[len("input:"):].strip()
            continue
        m = SUB_RE.match(line)
        if m:
            pending["sub"][m.group(1)] = (m.group(2), m.group(3), m.group(4))
            continue
        if line.startswith("  ") and line.strip():
            pending["notes"].append(line.strip())
            continue
        m = re.match(r"^(\S+)\s+events\s", line)
        if m:
            row = {"name": m.group(1), "fields": {}, **pending}
            for col, rx in ANALYSIS_FIELDS:
                f = re.search(rx, line)
                row["fields"][col] = f.group(1).replace(" ", "") if f else ""
            scenarios.append(row)
            pending = {"sub": {}, "notes": []}
    tail = [l for l in lines if l.startswith("(all scenarios")]
    return {"input": input_line, "scenarios": scenarios, "tail": tail,
            "final": final_line(lines, "analysis")}


def analysis_md(an):
    sc = an["scenarios"]
    out = []
    if an["input"]:
        out.append(f"Input: {an['input']}.\n")
    cols = [c for c, _ in ANALYSIS_FIELDS]
    out.append(table(["scenario"] + cols, [[s["name"]] + [s["fields"][c] for c in cols]
                                           for s in sc]))
    rolls = [(abs(float(s["fields"]["roll deg"]) - float(s["fields"]["roll truth deg"])), s["name"])
             for s in sc if s["fields"]["roll deg"] and s["fields"]["roll truth deg"]]
    if rolls:
        worst = max(rolls)
        out.append(f"\nThe camera's roll (the segment angles are levelled by it): "
                   f"{sum(r for r, _ in rolls) / len(rolls):.2f} degrees off on average, "
                   f"{worst[0]:.2f} at worst ({worst[1]}), over {len(rolls)} clips.")
    kinds = ["foot strike", "toe-off", "live"]
    out.append("\nEvents by kind (MAE ms, missed / false); `live` is the device's detector on "
               "the same tracked frames:\n")
    out.append(table(["scenario"] + kinds,
                     [[s["name"]] + [f"{s['sub'][k][0]} ({s['sub'][k][1]} / {s['sub'][k][2]})"
                                     if k in s["sub"] else "" for k in kinds] for s in sc]))
    out += note_lines(sc)
    return "\n".join(out)


# --- README summary -------------------------------------------------------

def readme_rows(results):
    """(label, {set: value}) for the README's short table, from the final lines."""
    rows = []

    def add(label, bench, fn):
        vals = {}
        for set_name, res in results.items():
            p = res.get(bench)
            if p is not None:
                try:
                    vals[set_name] = fn(p)
                except (KeyError, ValueError, IndexError):
                    vals[set_name] = "?"
        rows.append((label, vals))

    def seg_min(p):
        kv = key_values(p["final"])
        f1 = [(float(r[p["columns"].index("ours_f1")]), r[0]) for r in p["rows"]
              if re.match(r"^[\d.]+$", r[p["columns"].index("ours_f1")])]
        worst = min(f1)[1] if f1 else ""
        return f"{kv['f1_min']} ({worst})"

    add("segmentation F1, lowest clip", "segmentation", seg_min)
    def where(p, pattern, col, value):
        """'scenario angle' whose `col` prints as `value`, among angles matching pattern."""
        for s in p["scenarios"]:
            for angle, v in s["angles"].items():
                if re.search(pattern, angle) and col in v and abs(float(v[col]) - float(value)) < 5e-3:
                    return f"{s['name']} {angle}"
        return ""

    def tr_where(key, pattern, col):
        def fn(p):
            value = key_values(p["final"])[key]
            at = where(p, pattern, col, value)
            return f"{value} ({at})" if at else value
        return fn

    def first_joints(p):
        s = p["scenarios"][0]
        worst = [max(float(v["rmse_deg"]) for a, v in s["angles"].items() if a.endswith(j))
                 for j in ("_hip", "_knee", "_ankle")]
        return " / ".join(f"{w:.2f}" for w in worst) + f" ({s['name']})"

    add("tracking: lowest Pearson r of thigh, shank, foot", "tracking",
        tr_where("r_min", r"thigh|shank|foot", "r"))
    add("tracking: worst hip / knee / ankle RMSE, first clip (deg)", "tracking",
        first_joints)
    add("tracking: worst joint RMSE, any clip (deg)", "tracking",
        tr_where("joint_rmse_max_deg", r"hip|knee|ankle", "rmse_deg"))
    add("tracking: left/right swaps, lowest valid %", "tracking",
        lambda p: f"{key_values(p['final'])['swaps']}, {key_values(p['final'])['valid_pct']} %")
    add("gait events: mean MAE (ms), missed / false", "analysis",
        lambda p: f"{key_values(p['final'])['event_mae_ms']}, "
                  f"{key_values(p['final'])['missed']} / {key_values(p['final'])['false']}")
    def an_where(key, column):
        def fn(p):
            value = key_values(p["final"])[key]
            at = [s["name"] for s in p["scenarios"]
                  if s["fields"].get(column) and abs(float(s["fields"][column]) - float(value)) < 5e-3]
            return f"{value} ({at[0]})" if at else value
        return fn

    add("contact / flight time, worst error (%)", "analysis",
        lambda p: f"{an_where('contact_err_pct', 'contact %')(p)} / "
                  f"{an_where('flight_err_pct', 'flight %')(p)}")
    add("stride length estimated from the video, worst error (%)", "analysis",
        an_where("stride_len_est_err_pct", "L(calibration) %"))
    return rows


def readme_block(results, command):
    sets = list(results)
    header = ["measure (synthetic clips with exact truth)"] + [s or "figure" for s in sets]
    rows = []
    for label, vals in readme_rows(results):
        rows.append([label] + [vals.get(s, "not run") for s in sets])
    return (f"{BEGIN}\n{table(header, rows)}\n\nGenerated by `{command}`; all of it: "
            f"[docs/results.md](docs/results.md).\n{END}")


# --- main -----------------------------------------------------------------

PARSERS = {"segmentation": (parse_segmentation, segmentation_md),
           "tracking": (parse_tracking, tracking_md),
           "analysis": (parse_analysis, analysis_md)}

COMMANDS = {"segmentation": "stridecam-bench segmentation",
            "tracking": "stridecam-bench tracking",
            "analysis": "stridecam-bench analysis"}


def set_arguments(set_name):
    """A set of the randomised domain (dev, holdout); "scenarios" (or none):
    the generator's fixed scenarios."""
    if set_name in ("", "scenarios"):
        return ["--scenario", "all"]
    return ["--set", set_name]


def load(args, set_name, stem, bench_args):
    if args.bench:
        cmd = [args.bench] + bench_args + set_arguments(set_name)
        print("running: " + " ".join(cmd), file=sys.stderr)
        run = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)  # progress stays on stderr
        if run.returncode != 0:
            print(f"write_results: {' '.join(cmd)} exited {run.returncode}", file=sys.stderr)
            return None
        return run.stdout
    path = os.path.join(args.from_dir, f"{stem}-{set_name}.txt" if set_name else f"{stem}.txt")
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        print(f"write_results: {path} is missing or empty; skipped", file=sys.stderr)
        return None
    with open(path, encoding="utf-8") as f:
        # A file saved with 2>&1 may have the progress lines ("tracking bench:
        # rendering NAME ...") spliced into the middle of a table row.
        return PROGRESS_RE.sub("", f.read())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--bench", help="the stridecam-bench binary to run")
    src.add_argument("--from", dest="from_dir", help="a directory of saved outputs")
    ap.add_argument("--set", action="append", default=[], dest="sets",
                    help="a scenario set (passed as --set NAME; repeatable)")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--out", default=os.path.join(root, "docs", "results.md"))
    ap.add_argument("--readme", default=os.path.join(root, "README.md"),
                    help="'' to leave the README alone")
    ap.add_argument("--command", help="the regenerating command written into the output "
                                      "(default: this invocation)")
    args = ap.parse_args()
    command = args.command or "python3 tests/bench/write_results.py " + " ".join(
        a if " " not in a else repr(a) for a in sys.argv[1:])

    sets = args.sets or [""]
    results = {}
    for set_name in sets:
        results[set_name] = {}
        for name, stem, bench_args in BENCHES:
            text = load(args, set_name, stem, bench_args)
            results[set_name][name] = (PARSERS[name][0](text) if text is not None else None)

    md = [f"<!-- generated by: {command}; do not edit -->",
          "# Results",
          "",
          "Every figure below is parsed from the benchmarks' output by "
          "`tests/bench/write_results.py`; regenerate with the command in the first line. "
          "The clips are the generator's (`tests/synth/`), rendered from real "
          "motion-capture trials with exact truth. **holdout** is the randomised domain's "
          "held-out set (its own runner speed, bodies, scenes, cameras and encodings; never "
          "used to choose a threshold or a design): the product's figures. **dev** is the "
          "set that tuning may use. `stridecam-synth --set holdout --list` names the clips. "
          "How each stage works: [design/](design/); what was tried and not kept: "
          "[experiments.md](experiments.md).",
          "",
          "- `segmentation`: each scenario's silhouettes against the truth masks (F1, IoU, "
          "precision, recall), beside OpenCV's MOG2 on the same frames, and the cost per frame.",
          "- `tracking`: the real pipeline (segmenter silhouettes, tracker seed 1 unless "
          "`--seed S`) against the motion-capture angles: Pearson r, RMSE, bias, RMSE after the "
          "smoothing spline that `analyze` writes, left/right swaps.",
          "- `analysis`: the analyze pipeline on the tracked frames (`--input tracker`, the "
          "default): gait events against the force plate's, parameter errors in percent, the "
          "live detector (`live`) on the same frames.",
          "- Instructions per frame are measured under callgrind, not here: "
          "`FRAMES=120 tests/bench/callgrind_segmentation.sh build/host`, "
          "`sh tests/bench/callgrind_tracking.sh build/host`.",
          ""]
    for set_name, res in results.items():
        prefix = f"{set_name}: " if set_name else ""
        for name, _, _ in BENCHES:
            cmd = " ".join([COMMANDS[name]] + set_arguments(set_name))
            md.append(f"## {prefix}{name} (`{cmd}`)")
            md.append("")
            p = res[name]
            if p is None:
                md.append("Not available: the output was missing when this page was generated.")
                md.append("")
                continue
            md.append(PARSERS[name][1](p))
            md.append("")
            tail = (p.get("tail") or [])
            if p["final"] and p["final"] not in tail:
                tail = tail + [p["final"]]
            if tail:
                md.append("The benchmark's final lines, verbatim:")
                md.append("")
                md.append("```")
                md += tail
                md.append("```")
                md.append("")
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(md).rstrip() + "\n")

    if args.readme:
        with open(args.readme, encoding="utf-8") as f:
            readme = f.read()
        if BEGIN in readme and END in readme:
            head, rest = readme.split(BEGIN, 1)
            _, tail = rest.split(END, 1)
            with open(args.readme, "w", encoding="utf-8") as f:
                f.write(head + readme_block(results, command) + tail)
        else:
            print(f"write_results: {args.readme} has no {BEGIN} ... {END}; left alone",
                  file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
