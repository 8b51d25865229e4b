#!/usr/bin/python3
"""Makes a replay fixture from one game recorded against FIRASim + VSSReferee (PROVENANCE.md).

usage: make_fixture.py GAME_DIR OUT.txt
GAME_DIR holds the recorder's frames.csv.xz (every FIRASim frame) and referee.txt (every change of
VSSReferee's command). OUT gets, in `step` order, every referee command ("R step FOUL TEAM
QUADRANT ts HALF") and the frames ("F step" then the CSV's ball and robot columns): the frame just
before each command and one every 2 s of simulated time. Values are copied as recorded.
"""
import csv, lzma, os, sys

game, out = sys.argv[1], sys.argv[2]
commands = []
for line in open(os.path.join(game, "referee.txt")):
    f = line.split()
    if len(f) < 7 or not f[1].startswith("step="):
        continue
    kv = dict(x.split("=", 1) for x in f[1:])
    commands.append((int(kv["step"]), kv["foul"], kv["team"], kv["quadrant"], kv["ts"], kv["half"]))
frames = []
with lzma.open(os.path.join(game, "frames.csv.xz"), "rt") as fh:
    rows = csv.reader(fh)
    header = next(rows)
    for r in rows:
        frames.append((int(r[1]), r[2:]))
keep = set()
last_kept = None
for i, (step, _) in enumerate(frames):
    if last_kept is None or step - last_kept >= 2000:
        keep.add(i); last_kept = step
j = 0
for c in commands:  # the frame just before each command
    while j + 1 < len(frames) and frames[j + 1][0] < c[0]:
        j += 1
    if frames[j][0] < c[0]:
        keep.add(j)
events = [(frames[i][0], 0, "F %d %s" % (frames[i][0], " ".join(frames[i][1]))) for i in keep]
events += [(c[0], 1, "R %d %s %s %s %s %s" % c) for c in commands]
events.sort()
with open(out, "w") as o:
    o.write("# Replay fixture made by make_fixture.py from %s (see PROVENANCE.md).\n" % os.path.basename(game))
    o.write("# F step %s\n" % " ".join(header[2:]))
    o.write("# R step foul team quadrant half_time_s half\n")
    for _, _, line in events:
        o.write(line + "\n")
