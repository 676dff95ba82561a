"""ElectricShip's Python side: the trials, the main job's maneuver, the scenarios, the sweep, the
benchmarks, the co-simulation demos and the checks, as one package (scripts/electricship/).

scripts/setup installs it into .venv as an editable install (scripts/pyproject.toml); the commands
scripts/<name> run its modules (`python -m electricship.<module>`), and tests and examples import
it as `electricship.<module>` — no sys.path edits anywhere. docs/scripts.md lists the modules.
"""
