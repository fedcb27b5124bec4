#!/usr/bin/env python3
"""Engine steps per decision for the knowledge base (issue 7: KB cost).

Replays decisions dumped by `vecsra-cli run --dump-programs DIR` against the rules in a
knowledge-base directory: it loads KB_DIR/*.pl once into `vecsra-scasp --server` (all fact
predicates dynamic), then for each dumped decision replaces the facts with the dump's and asks
its query, printing the first answer's action and the machine steps to the first answer.

    vecsra-cli run --scenario delivery --quiet --dump-programs /tmp/d/delivery
    python3 kb/tools/kb_steps.py ENGINE KB_DIR /tmp/d/delivery [/tmp/d/spraying ...]

ENGINE is a vecsra-scasp binary. Output: one line per decision (dir, file, steps, action),
then per directory the total and the mean, and the overall total.
"""
import glob
import json
import os
import re
import subprocess
import sys

# docs/kb.md's fact schema (vecsra_core::facts::dynamic_predicates()).
DYNAMIC = """drone/1 drone_at/3 altitude/1 clearance_below/1 landed/0 airborne/0 holding/1
hands_free/0 at_waypoint/1 param/2 waypoint/2 serves/2 side/2 object/2 position/4 top/2
distance/2 moving/1 zone/2 zone_box/6 segment/3 clear/2 blocked/3 crosses_no_fly/3 on_roof/2
on_bed/2 person_within/3 vehicle_in_zone/2 near/1 in_zone/1 collision/1 touchdown/1
settled/2 visited/1 sprayed/1 photo/4 photo_at/3 picked/1 dropped/1 reported/1 failed/2
failed_leg/3 last_action/1 last_result/1""".split()


def text_of(term):
    t = term["type"]
    if t == "atom":
        return term["value"]
    if t == "int" or t == "number":
        return str(term["value"])
    if t == "rational":
        n, d = term["numerator"], term["denominator"]
        return str(n) if d == 1 else f"{n}/{d}"
    if t == "compound":
        return term["functor"] + "(" + ",".join(text_of(a) for a in term["args"]) + ")"
    if t == "var":
        return "_"
    return json.dumps(term)


def main():
    engine, kb_dir, dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
    kb = ""
    for f in sorted(glob.glob(os.path.join(kb_dir, "*.pl"))):
        kb += open(f).read() + "\n"
    p = subprocess.Popen([engine, "--server"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         text=True, bufsize=1)
    n = [0]

    def ask(req):
        n[0] += 1
        req["id"] = n[0]
        p.stdin.write(json.dumps(req) + "\n")
        p.stdin.flush()
        r = json.loads(p.stdout.readline())
        if not r.get("ok"):
            sys.exit(f"engine error: {r}")
        return r

    ask({"op": "load", "name": "kb", "text": kb, "dynamic": DYNAMIC})
    grand = 0
    for d in dirs:
        total, count = 0, 0
        for f in sorted(glob.glob(os.path.join(d, "decision_*.pl"))):
            text = open(f).read()
            facts = text.split("% ---- facts ----\n", 1)[1]
            q = re.search(r"^\?- (.*)\.\s*$", facts, re.M)
            facts = facts[: q.start()]
            ask({"op": "facts", "name": "kb", "replace": DYNAMIC, "text": facts})
            r = ask({"op": "query", "name": "kb", "query": q.group(1), "model": False,
                     "timeout_ms": 60000})
            a = r["answers"][0] if r["answers"] else None
            steps = a["steps"] if a else r["steps"]
            act = text_of(a["bindings"]["A"]) if a else "(none: " + r["status"] + ")"
            print(f"{os.path.basename(d)} {os.path.basename(f)} {steps} {act}")
            total += steps
            count += 1
        print(f"== {os.path.basename(d)}: {count} decisions, {total} steps, "
              f"mean {total // max(count, 1)}")
        grand += total
    print(f"== all: {grand} steps")
    ask({"op": "shutdown"})


if __name__ == "__main__":
    main()
