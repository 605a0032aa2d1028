#!/usr/bin/env python3
"""How often the recorded ETH/UCY people themselves come closer than two disc radii.

A floor for the recorded scenes (docs/recorded.md): the robot is a disc of 0.3 m among people
given the same radius; if the people of a scene overlap each other that often, a robot walking
among them cannot be expected to do much better. For each scene: the share of people who at some
annotated frame are within 2 r (centre distance) of another person, and the same for the people
who walk (mean speed > 0.3 m/s). The recordings are read by the sinav module, with the C++
reader's time base (ETH's annotations 2/3 s apart, the others' 0.4 s); $SINAV_DATA_DIR picks
another data directory.

    PYTHONPATH=build/python python3 scripts/recorded_contacts.py [--radius 0.3]
"""
import argparse
import collections
import math

import sinav


def read(recording):
    """The people of one recording (a dict of sinav.recordings) by frame and by person."""
    frames = collections.defaultdict(list)  # frame -> [(id, x, y)]
    tracks = collections.defaultdict(list)  # id -> [(frame, x, y)]
    for p in recording["people"]:
        for k, (x, y) in enumerate(p["points"]):
            frame = p["first_frame"] + k * recording["frame_step"]
            frames[frame].append((p["id"], x, y))
            tracks[p["id"]].append((frame, x, y))
    return frames, tracks


def walking(track, annotation_seconds):
    if len(track) < 2:
        return False
    length = sum(math.dist(a[1:], b[1:]) for a, b in zip(track, track[1:]))
    return length / (annotation_seconds * (len(track) - 1)) > 0.3


def contacts(recording, radius):
    frames, tracks = read(recording)
    touched = set()
    for people in frames.values():
        for i in range(len(people)):
            for j in range(i + 1, len(people)):
                if math.dist(people[i][1:], people[j][1:]) < 2.0 * radius:
                    touched.add(people[i][0])
                    touched.add(people[j][0])
    walkers = {pid for pid, t in tracks.items() if walking(t, recording["annotation_seconds"])}
    return len(tracks), len(touched), len(walkers), len(touched & walkers)


def replayed_scenes():
    """eth, hotel, univ, zara1, zara2: the recorded scenes without their _reactive twins."""
    return [n for n in sinav.recorded_scene_names() if not n.endswith("_reactive")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--radius", type=float, default=0.3, help="disc radius of every person, m")
    args = ap.parse_args()
    print(f"| scene | people | within {2 * args.radius:g} m of someone | walkers | "
          "walkers within |")
    print("|---|---|---|---|---|")
    for scene in replayed_scenes():
        n = t = w = tw = 0
        for recording in sinav.recordings(scene):
            a, b, c, d = contacts(recording, args.radius)
            n, t, w, tw = n + a, t + b, w + c, tw + d
        print(f"| {scene} | {n} | {100.0 * t / n:.0f} % | {w} | {100.0 * tw / max(w, 1):.0f} % |")


if __name__ == "__main__":
    main()
