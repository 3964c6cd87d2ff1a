#!/usr/bin/env python3
"""Decodes the vendored CrazyPAD logs with Bitcraze's reference decoder and writes what it gives
to data/crazypad/reference.json, for the Rust importer's test (tests/suite/flightlog.rs).

Bitcraze's decoder is `tools/usdlog/cfusdlog.py` of crazyflie-firmware (GPL-3.0, so not
vendored here); pass its path in CFUSDLOG:

    CFUSDLOG=/path/to/crazyflie-firmware/tools/usdlog/cfusdlog.py python3 scripts/cfusd_reference.py

For every file, event type and variable (and the timestamps) the JSON holds the record count,
the first and last value, and the SHA-256 of every value as little-endian float64 (numpy's
conversion of what the decoder returns): equal hashes mean every value is equal, bit for bit.
Needs numpy.
"""
import hashlib
import importlib.util
import json
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data" / "crazypad"


def main() -> None:
    path = os.environ.get("CFUSDLOG")
    if not path:
        sys.exit("set CFUSDLOG to the path of Bitcraze's tools/usdlog/cfusdlog.py")
    spec = importlib.util.spec_from_file_location("cfusdlog", path)
    cfusdlog = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cfusdlog)
    files = {}
    for f in sorted(p for p in DATA.glob("*/*") if p.is_file()):
        decoded = cfusdlog.decode(str(f))
        events = {}
        for name, columns in decoded.items():
            variables = {}
            for var, values in columns.items():
                v = np.asarray(values, dtype="<f8")
                variables[var] = {
                    "count": int(v.size),
                    "first": float(v[0]),
                    "last": float(v[-1]),
                    "sha256": hashlib.sha256(v.tobytes()).hexdigest(),
                }
            events[name] = variables
        files[str(f.relative_to(DATA))] = events
    out = DATA / "reference.json"
    out.write_text(json.dumps({"decoder": "bitcraze crazyflie-firmware tools/usdlog/cfusdlog.py", "files": files}, indent=1, sort_keys=True) + "\n")
    print(f"{out}: {len(files)} files")


if __name__ == "__main__":
    main()
