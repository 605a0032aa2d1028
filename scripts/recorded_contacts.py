#!/usr/bin/env python3
"""How often the recorded ETH/UCY people themselves come closer than two disc radii.

A floor for the recorded scenes (docs/recorded.md): the robot is a disc of 0.3 m among people
given the same radius; if the people of a scene overlap each other that often, a robot walking
among them cannot be expected to do much better. For each scene: the share of people who at some
annotated frame are within 2 r (centre distance) of another person, and the same for the people
who walk (mean speed > 0.3 m/s). Standard library only.

    python3 scripts/recorded_contacts.py [--radius 0.3] [--data data/eth_ucy]
"""
import argparse
import collections
import math
import os

SCENES = {"eth": ["biwi_eth"], "hotel": ["biwi_hotel"], "univ": ["students001", "students003"],
          "zara1": ["crowds_zara01"], "zara2": ["crowds_zara02"]}
FRAME_DT = 0.4  # s between annotations (10 frames at 25 fps)


def read(path):
    frames = collections.defaultdict(list)  # frame -> [(id, x, y)]
    tracks = collections.defaultdict(list)  # id -> [(frame, x, y)]
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) != 4:
                continue
            frame, pid, x, y = int(float(parts[0])), int(float(parts[1])), float(parts[2]), float(parts[3])
            frames[frame].append((pid, x, y))
            tracks[pid].append((frame, x, y))
    return frames, tracks


def walking(track):
    if len(track) < 2:
        return False
    length = sum(math.dist(a[1:], b[1:]) for a, b in zip(track, track[1:]))
    return length / (FRAME_DT * (len(track) - 1)) > 0.3


def contacts(path, radius):
    frames, tracks = read(path)
    touched = set()
    for people in frames.values():
        for i in range(len(people)):
            for j in range(i + 1, len(people)):
                if math.dist(people[i][1:], people[j][1:]) < 2.0 * radius:
                    touched.add(people[i][0])
                    touched.add(people[j][0])
    walkers = {pid for pid, t in tracks.items() if walking(t)}
    return len(tracks), len(touched), len(walkers), len(touched & walkers)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--radius", type=float, default=0.3, help="disc radius of every person, m")
    ap.add_argument("--data", default=os.path.join(here, "..", "data", "eth_ucy"))
    args = ap.parse_args()
    print(f"| scene | people | within {2 * args.radius:g} m of someone | walkers | "
          "walkers within |")
    print("|---|---|---|---|---|")
    for scene, files in SCENES.items():
        n = t = w = tw = 0
        for name in files:
            a, b, c, d = contacts(os.path.join(args.data, name + ".txt"), args.radius)
            n, t, w, tw = n + a, t + b, w + c, tw + d
        print(f"| {scene} | {n} | {100.0 * t / n:.0f} % | {w} | {100.0 * tw / max(w, 1):.0f} % |")


if __name__ == "__main__":
    main()
