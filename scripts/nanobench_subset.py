#!/usr/bin/env python3
"""Writes data/nanobench/: a train and test subset of NanoBench's Crazyflie 2.1 flights, trimmed
to the columns quadsim reads (`NANOBENCH_COLUMNS` in src/flightlog/nanobench.rs, and `t`), as
Parquet, with each flight's metadata and a reference.json of what the source CSVs hold.

NanoBench (BSD 3-Clause) is syediu/nanobench-iros2026 on GitHub; pass the folder of its CSVs:

    NANOBENCH_DIR=/path/to/nanobench-iros2026/datasets/dataset python3 scripts/nanobench_subset.py

For every flight and column, reference.json holds the row count, the first and last value as
the CSV writes them, and the SHA-256 of every value parsed from its decimal text (Python's
float(): correctly rounded, as Rust's parse is) as little-endian float64: equal hashes mean the
vendored Parquet holds the CSV's values bit for bit. The test `flightlog_nanobench` in
tests/suite checks the vendored files against it. Needs pyarrow.
"""
import csv
import hashlib
import json
import os
import shutil
import struct
import sys
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "data" / "nanobench"

# Fitted on: slow and medium tracking flights; held out: others, fast ones included.
TRAIN = [
    "B2_circle_slow_rep1",
    "B2_circle_medium_rep1",
    "B3_figure8_slow_rep1",
    "B3_figure8_medium_rep1",
    "B8_star_slow_rep1",
    "B8_star_medium_rep1",
]
TEST = [
    "B2_circle_fast_rep1",
    "B3_figure8_fast_rep1",
    "B7_oval_fast_rep1",
    "B8_star_fast_rep1",
]
# NANOBENCH_COLUMNS' sources, in the CSV's order.
COLUMNS = [
    "t", "px", "py", "pz", "qx", "qy", "qz", "qw", "roll", "pitch", "yaw", "vx", "vy", "vz",
    "imu_acc_x", "imu_acc_y", "imu_acc_z", "imu_gyro_x", "imu_gyro_y", "imu_gyro_z",
    "motor_motor_m1", "motor_motor_m2", "motor_motor_m3", "motor_motor_m4", "pwr_pm_vbat",
]


def main() -> None:
    src = os.environ.get("NANOBENCH_DIR")
    if not src:
        sys.exit("set NANOBENCH_DIR to NanoBench's datasets/dataset folder")
    src = Path(src)
    OUT.mkdir(parents=True, exist_ok=True)
    reference = {}
    for name in TRAIN + TEST:
        with open(src / f"{name}.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        text = {c: [r[c] for r in rows] for c in COLUMNS}
        values = {c: [float(v) for v in text[c]] for c in COLUMNS}
        table = pa.table({c: pa.array(values[c], pa.float64()) for c in COLUMNS})
        pq.write_table(table, OUT / f"{name}.parquet", compression="snappy", use_dictionary=False, use_byte_stream_split=True)
        shutil.copy(src / f"{name}_metadata.yaml", OUT / f"{name}_metadata.yaml")
        reference[name] = {
            "set": "train" if name in TRAIN else "test",
            "rows": len(rows),
            "columns": {
                c: {
                    "first": text[c][0],
                    "last": text[c][-1],
                    "sha256": hashlib.sha256(
                        b"".join(struct.pack("<d", v) for v in values[c])
                    ).hexdigest(),
                }
                for c in COLUMNS
            },
        }
    (OUT / "reference.json").write_text(json.dumps(reference, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
