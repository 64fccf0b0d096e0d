"""How close the pre-run memory estimate (validate.schema.estimate_memory) is to the peak
memory one simulation allocates (tracemalloc, numpy arrays included).

    python benchmarks/bench_memory_estimate.py

Prints, per configuration: steps, channels, estimated bytes, measured peak and their ratio.
The estimate guards the time/memory limit checked before a run starts; it should be of the
right order (ratio ~0.5..3), not exact.
"""

from __future__ import annotations

import tracemalloc

from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from validate import schema
from validate.build import build_models
from vbisim.result import crossing_metrics
from vbisim.solve import simulate

CONFIGS = [
    ["vehicle=tno_7dof", "bridge=rigid", "road=iso8608", "scenario.approach_m=200"],
    ["vehicle=dump_8dof", "bridge=simple_beam", "bridge.n_modes=40", "road=iso8608"],
    ["vehicle=sprung_mass", "bridge=simple_beam", "bridge.n_modes=100", "speed_kmh=90"],
]


def main() -> None:
    schema.register()
    with initialize_config_module("validate.conf", version_base="1.3"):
        for overrides in CONFIGS:
            # the step-per-period check is beside the point here (memory only)
            ov = [*overrides, "solver.min_steps_per_period=0", "tracking=off"]
            cfg = OmegaConf.to_container(compose("config", overrides=ov), resolve=True)
            steps = schema.estimate_steps(cfg)
            estimate, channels = schema.estimate_memory(cfg, steps)
            models = build_models(cfg)
            tracemalloc.start()
            result = simulate(models.vehicle, models.road, models.scenario, models.bridge)
            crossing_metrics(result)
            _, peak = tracemalloc.get_traced_memory()
            tracemalloc.stop()
            print(
                f"{' '.join(overrides):70s} steps {steps:7d} channels {channels:5d} "
                f"estimate {estimate / 2**20:8.1f} MiB  peak {peak / 2**20:8.1f} MiB  "
                f"ratio {estimate / peak:5.2f}"
            )


if __name__ == "__main__":
    main()
