"""config/mutation.yaml covers what the issue asks `make mutation` to cover: every module of cpg_core and of
aibo_bridge's URBI boundary is some target's, and every file a target names exists (a renamed module or test
would otherwise drop out of the mutation runs without a word)."""
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parent.parent
TARGETS = yaml.safe_load((REPO / "config" / "mutation.yaml").read_text())["targets"]


def test_every_core_and_urbi_module_is_a_mutation_target():
    mutated = {m for t in TARGETS.values() for m in t["modules"]}
    modules = [p for folder in ("src/cpg_core/cpg_core", "src/aibo_bridge/aibo_bridge/urbi")
               for p in sorted((REPO / folder).glob("*.py")) if p.name != "__init__.py"]
    assert modules
    missing = [str(p.relative_to(REPO)) for p in modules if str(p.relative_to(REPO)) not in mutated]
    assert not missing, f"no target of config/mutation.yaml mutates {missing}"


def test_every_file_a_target_names_exists():
    named = {f for t in TARGETS.values() for f in (*t["modules"], *t["tests"])}
    assert not [f for f in sorted(named) if not (REPO / f).is_file()]
