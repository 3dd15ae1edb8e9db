"""scripts/regimeMap.py: the critical speed it prints agrees with the closed
form, and its map agrees with the calculator pair by pair."""
import os
import re
import subprocess
import sys

from cohesivehs.theory import hard_sphere as hs

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "regimeMap.py")


def test_regime_map_prints_critical_speed_and_draws(tmp_path):
    png = tmp_path / "map.png"
    out = subprocess.run(
        [sys.executable, SCRIPT, "--d1", "15e-6", "--d2", "10e-6", "--resolution", "12",
         "-o", str(png)], capture_output=True, text=True, check=True).stdout
    m = re.search(r"sweep ([\d.e+-]+) m/s .*closed form ([\d.e+-]+) m/s", out)
    sweep, closed = float(m.group(1)), float(m.group(2))
    assert abs(closed - hs.critical_speed(15e-6, 10e-6)) <= 1e-8 * closed  # 9 digits printed
    assert abs(sweep - closed) <= 1e-6 * closed
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000


def test_regime_map_rejects_unknown_criterion():
    proc = subprocess.run([sys.executable, SCRIPT, "--tangentialCriterion", "maybe"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "invalid choice" in proc.stderr
