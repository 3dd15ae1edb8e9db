"""scripts/setup.sh stops with a clear message on a machine that is not
Debian 12, before it changes anything."""
import os
import subprocess

SETUP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "setup.sh")


def run_on(tmp_path, text):
    release = tmp_path / "os-release"
    release.write_text(text)
    env = dict(os.environ, SETUP_OS_RELEASE=str(release))
    return subprocess.run(["bash", SETUP], capture_output=True, text=True, env=env)


def test_setup_refuses_other_systems(tmp_path):
    proc = run_on(tmp_path, 'ID=ubuntu\nVERSION_ID="22.04"\nPRETTY_NAME="Ubuntu 22.04 LTS"\n')
    assert proc.returncode == 1
    assert "Ubuntu 22.04 LTS" in proc.stderr and "Debian 12 (bookworm) is required" in proc.stderr
    proc = run_on(tmp_path, 'ID=debian\nVERSION_ID="11"\nPRETTY_NAME="Debian GNU/Linux 11"\n')
    assert proc.returncode == 1 and "Debian GNU/Linux 11" in proc.stderr
    assert "== setup: installing" not in proc.stdout


def test_setup_refuses_without_os_release(tmp_path):
    env = dict(os.environ, SETUP_OS_RELEASE=str(tmp_path / "missing"))
    proc = subprocess.run(["bash", SETUP], capture_output=True, text=True, env=env)
    assert proc.returncode == 1 and "this is not Debian 12" in proc.stderr
