"""tune_gait on a real PostgreSQL server (Optuna's RDB storage, its distributed mode) that the test starts itself."""
import subprocess
from pathlib import Path

import optuna
import psycopg
import pytest

from sim_bridge.tuning.study import FINISHED
from support.postgres import PostgresServer
from support.processes import executable_path, ros_env

pytestmark = pytest.mark.sim

TINY = Path(__file__).parent / "fixtures" / "tuning_tiny.yaml"


@pytest.fixture(scope="module")
def postgres():
    with PostgresServer() as pg:
        yield pg


def test_two_workers_share_a_study_in_postgresql_and_a_rerun_continues_it(postgres, tmp_path):
    cmd = [str(executable_path("sim_bridge", "tune_gait")), str(TINY), "--storage", postgres.url,
           "--workers", "2", "--report", str(tmp_path / "report"), "--output", str(tmp_path / "mapping_tiny.yaml"),
           "--no-progress", "--no-plots"]
    out = subprocess.run(cmd + ["--trials", "4"], capture_output=True, text=True, env=ros_env(), timeout=240)
    assert out.returncode == 0, out.stdout + out.stderr
    assert postgres.url in out.stdout
    study = optuna.load_study(study_name="tiny", storage=postgres.url)
    finished = [t for t in study.get_trials() if t.state in FINISHED]
    assert len(finished) == 4 and len({t.user_attrs["worker"] for t in finished}) == 2
    # the trials really are rows of the server's database (not a local fallback)
    with psycopg.connect(host="127.0.0.1", port=postgres.port, user="postgres", dbname="postgres") as conn:
        with conn.cursor() as cur:
            cur.execute("SELECT count(*) FROM trials t JOIN studies s ON s.study_id = t.study_id "
                        "WHERE s.study_name = 'tiny'")
            assert cur.fetchone()[0] == 4
    assert not (tmp_path / "report" / "study.journal").exists()
    again = subprocess.run(cmd + ["--trials", "5", "--workers", "1"], capture_output=True, text=True, env=ros_env(), timeout=240)
    assert again.returncode == 0, again.stdout + again.stderr
    assert "4 finished trial(s)" in again.stdout
    trials = optuna.load_study(study_name="tiny", storage=postgres.url).get_trials()
    assert sum(t.state in FINISHED for t in trials) == 5
    assert "Study 'tiny' in postgresql://" in (tmp_path / "mapping_tiny.yaml").read_text()
