"""The calibration check: two-particle pairCollision runs at 0.9 and 1.1
times the calibrated critical speed (calibration.csv)."""
import os

from .. import readers
from ..cases.pair import pair_case
from .core import run_case, write_csv


def part_calibrate(out, cal):
    """Two-particle pairCollision runs at 0.9 and 1.1 times the calibrated
    critical speed: the slower must stay in contact, the faster leave."""
    rows = []
    for factor in (0.9, 1.1):
        d = os.path.join(out, "cases", "calibration", "pair_%g" % factor)
        run_case(pair_case(d, factor * cal["vHard"], cal))
        c = readers.read_contacts(d)
        rows.append({"speedFactor": factor, "speed": factor * cal["vHard"],
                     "onsets": int(c["onsets"][-1]), "ends": int(c["ends"][-1]),
                     "open": int(c["open"][-1])})
        print(rows[-1], flush=True)
    write_csv(os.path.join(out, "calibration.csv"), rows, list(rows[0]))
    return rows
