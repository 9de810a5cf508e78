"""The registry of `tools/reproduce.py`: every table and figure the README, docs/*.md and
benchmarks/README.md quote, as targets of the commands that regenerate them.

A command is written as a user types it from the repository root (`pml-sumo ...`, `python
SCRIPT ...`, leading `VAR=value` words set the environment). Two placeholders:
- `{out}`: in a quick variant, the folder of that quick run (`--quick --out DIR`, else a temporary
  one), so that a quick run never writes over committed docs, reports or `runs/`;
- `{towns:DIR}`: `--town DIR/NAME/NAME.net.xml` for every network folder `make-networks` wrote
  into DIR (the shell loops of the docs, `VAL=$(for n in DIR/*/; ...)`).

Agents are named as registered today (`CHANGELOG.md#agent-names-over-time` maps the names the
tables were measured under); a table measured at an older commit is reproduced with today's code.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Command:
    full: str               # the documented command
    quick: str | None       # the same on a tiny budget (outputs under {out}); None: `why_no_quick`
    why_no_quick: str = ""

    def __post_init__(self) -> None:
        if self.quick is None and not self.why_no_quick:
            raise ValueError(f"command {self.full!r} has no quick variant and no reason why")


@dataclass(frozen=True)
class Target:
    name: str
    description: str
    produces: tuple[str, ...]               # the docs tables and figures (file#section or file)
    commands: tuple[Command, ...] = field(default_factory=tuple)


def C(full: str, quick: str | None = None, why_no_quick: str = "") -> Command:
    return Command(" ".join(full.split()), None if quick is None else " ".join(quick.split()), why_no_quick)


# options that cut any `pml-sumo evaluate` down to a smoke run; the quick variants of suite runs
# and matrices drive village (each suite run loads every network of its suite; highway is the
# slowest town to load), but for one run of each suite
Q = "--max-episodes 1 --workers 1 --no-progress"
Q2 = "--max-episodes 2 --workers 1 --no-progress"
# procedural networks for quick runs: one small grid
QNETS = "pml-sumo make-networks --family grid --count 1 --seed 0 --out {out}/nets"
QCOLLECT = "--preset tiny --pairs 80 --shard-size 40 --image-size 64 --egos 8 --workers 1"
# the default `pml`'s junction rule before the heading hold (docs/generalisation.md)
# the default pml before it followed the kerb, before the heading held across a 'straight' junction,
# and before its junction rules
# the default pml before it remembered the kerb and kept its lane along it
PML_MEMORY_BEFORE = "--agent-option pml:kerb_memory_s=0 --agent-option pml:kerb_lane_keeping=false"
PML_KERB_BEFORE = (f"{PML_MEMORY_BEFORE} --agent-option pml:kerb_lookahead_m=0 --agent-option pml:kerb_bends_above_1pm=0 "
                   "--agent-option pml:left_turn_lookahead_m=0")
PML_STRAIGHT_BEFORE = f"{PML_KERB_BEFORE} --agent-option pml:straight_through_m=0"
PML_TURNS_BEFORE = (f"{PML_STRAIGHT_BEFORE} --agent-option pml:junction_hold_m=0 "
                    "--agent-option pml:turn_curvature_1pm=0.08333333333333333 "
                    "--agent-option pml:right_turn_curvature_1pm=0.08333333333333333")
TOWNS4 = ("highway", "mountain", "bridges", "village")
# today's comparison: the agents of equal inputs (mask + speed + command), the paper's rule, and the
# privileged references (map); the oracles (the exact simulator imagining) are left out for time
MATRIX_AGENTS = "pml bc ppo pml-straight mp pml-map"


def agents(names: str) -> str:
    return " ".join(f"--agent {a}" for a in names.split())


def make_networks(seed: int, out: str, families: tuple[str, ...] = ("grid", "spider", "random", "ramps"),
                  count: int = 2, quick: bool = True) -> list[Command]:
    """`make-networks` per family; the first makes the quick run's one network (`quick`), unless an
    earlier command of the target made it."""
    return [C(f"pml-sumo make-networks --family {f} --count {count} --seed {seed} --out {out}",
              QNETS if quick and i == 0 else None, "" if quick and i == 0 else "one quick network serves every family")
            for i, f in enumerate(families)]


TARGETS: tuple[Target, ...] = (
    # ---- README.md
    Target("town-images", "the four towns drawn (README's town pictures)",
           ("README.md#towns", "docs/img/highway.png", "docs/img/mountain.png", "docs/img/bridges.png",
            "docs/img/village.png"),
           tuple(C(f"pml-sumo show-town {t} -o docs/img/{t}.png", f"pml-sumo show-town {t} -o {{out}}/{t}.png")
                 for t in TOWNS4)),
    Target("test-suite", "the blind test suite (README's results table; ppo's row)",
           ("README.md#results", "docs/gym.md#the-ppo-baseline-ppo"),
           (C("pml-sumo evaluate --suite test --out runs/test_blind --workers 2",
              f"pml-sumo evaluate --suite test --out {{out}}/test_blind {Q2}"),
            C("pml-sumo evaluate --suite test --agent mp --agent ppo --out runs/test_ppo --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent ppo --out {{out}}/test_ppo {Q2}"),
            # the second run (commit 735ca9a), its pml pinned by the options of the rules since
            C(f"pml-sumo evaluate --suite test --agent mp --agent pml {PML_TURNS_BEFORE} --out runs/test_second --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml {PML_TURNS_BEFORE} "
              f"--out {{out}}/test_second {Q2}"),
            # the third run (commit 141662b: the kerb rules), to report today's pml; nothing chosen on it
            C(f"pml-sumo evaluate --suite test --agent mp --agent pml {PML_MEMORY_BEFORE} --out runs/test_third "
              "--workers 2", None, "the quick run of the second stands for it"),
            # the fourth run (commit 32b659f, the kerb memory kept the lane everywhere: `git checkout
            # 32b659f` reruns it) and the fifth (the synthetic view kept next to the kerb), each to
            # report the pml of its commit; nothing chosen on either
            C("pml-sumo evaluate --suite test --agent mp --agent pml --out runs/test_fifth --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --out {{out}}/test_fifth {Q2}"))),
    Target("validation-suite", "the validation suite with today's pml and ppo (README's results, gym.md's ppo table)",
           ("README.md#results", "docs/gym.md#the-ppo-baseline-ppo"),
           (C("pml-sumo evaluate --suite validation --agent mp --agent pml --out runs/val --workers 2",
              f"pml-sumo evaluate --suite validation --agent mp --agent pml --out {{out}}/val {Q2}"),
            C("pml-sumo evaluate --suite validation --agent mp --agent ppo --out runs/val_ppo --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent ppo --out {{out}}/val_ppo {Q2}"))),
    Target("ppo-matrix", "ppo beside pml and bc on the default matrix (gym.md's ppo table)",
           ("docs/gym.md#the-ppo-baseline-ppo",),
           (C("pml-sumo evaluate --agent mp --agent pml --agent bc --agent ppo --out runs/eval_ppo "
              "--report runs/eval_ppo_report --workers 2",
              f"pml-sumo evaluate --agent mp --agent pml --agent bc --agent ppo --town village --out {{out}}/eval_ppo "
              f"--report {{out}}/eval_ppo_report --no-plots {Q}"),)),
    # ---- docs/results.md
    Target("default-matrix", "the default matrix (4 towns x A, B, C x every lane), today's agents and references",
           ("docs/results.md#default-matrix",),
           (C(f"pml-sumo evaluate {agents(MATRIX_AGENTS)} --out runs/eval --report runs/eval_report --workers 2",
              f"pml-sumo evaluate --town village {agents(MATRIX_AGENTS)} --out {{out}}/eval --report {{out}}/eval_report "
              f"--no-plots {Q}"),)),
    Target("speed-dynamics", "success and deviation against speed, kinematic and single-track dynamics",
           ("docs/results.md#speed-and-dynamics",),
           (C("pml-sumo evaluate --town highway --track A --lane 0 --lane 1 --agent pml --agent bc --agent ppo "
              "--agent mp --agent pml-map --perturbation none --perturbation speed-50:speed_kmh=50 --perturbation "
              "speed-70:speed_kmh=70 --perturbation speed-90:speed_kmh=90 --dynamics kinematic --dynamics "
              "single-track --out runs/speed --report runs/speed_report --workers 2",
              "pml-sumo evaluate --town village --track A --lane 0 --agent mp --perturbation none "
              "--perturbation speed-90:speed_kmh=90 --dynamics kinematic --dynamics single-track "
              "--out {out}/speed --report {out}/speed_report --no-plots --max-episodes 2 --workers 1 "
              "--no-progress"),)),
    Target("robustness-suite", "graded robustness: 12 families x 5 severities (tables, curves, docs/report_robustness)",
           ("docs/results.md#robustness", "docs/report_robustness/index.md"),
           (C("pml-sumo evaluate --suite robustness --agent pml --agent bc --agent ppo --agent mp --out runs/rob --report docs/report_robustness --workers 2",
              "pml-sumo evaluate --suite robustness --agent mp --family mask-flip --town village --seed 0 "
              "--out {out}/rob --report {out}/report_robustness --max-episodes 2 --workers 1 --no-progress"),)),
    Target("corl2017", "the CoRL2017-style benchmark on the small towns (docs/report_corl)",
           ("docs/results.md#corl2017-style-benchmark", "docs/report_corl/index.md"),
           (C("pml-sumo evaluate --town village --town bridges --start ideal --agent pml --agent bc --agent ppo "
              "--agent pml-straight --agent mp --agent pml-map --corl --no-lane-suite --workers 2 --out runs/eval_corl "
              "--report docs/report_corl",
              "pml-sumo evaluate --town village --start ideal --agent mp --corl --no-lane-suite "
              f"--out {{out}}/eval_corl --report {{out}}/report_corl --no-plots {Q}"),)),
    # ---- docs/evaluation.md
    Target("mp-dynamics-starts", "the privileged mp from imperfect starts under both dynamics",
           ("docs/evaluation.md#dynamics-kinematic-default-or-single-track",),
           (C("python studies/mp_dynamics_starts.py", "python studies/mp_dynamics_starts.py"),)),
    # ---- docs/generalisation.md
    Target("validation-junction-hold", "the default pml at commanded junctions (the heading held, turn radii) "
           "on the validation suite, two seeds",
           ("docs/generalisation.md#the-default-pml-at-commanded-junctions-on-the-validation-suite",),
           (C(f"pml-sumo evaluate --suite validation --agent mp --agent pml {PML_TURNS_BEFORE} "
              "--out runs/val_before_hold_s0 --workers 2",
              f"pml-sumo evaluate --town village --track B --agent mp --agent pml {PML_TURNS_BEFORE} "
              f"--out {{out}}/val_before_hold {Q2}"),
            C(f"pml-sumo evaluate --suite validation --agent mp --agent pml {PML_STRAIGHT_BEFORE} "
              "--out runs/val_junction_hold --workers 2",
              f"pml-sumo evaluate --town village --track B --agent mp --agent pml {PML_STRAIGHT_BEFORE} "
              f"--out {{out}}/val_junction_hold {Q2}"),
            C(f"pml-sumo evaluate --suite validation --seed 1 --agent mp --agent pml {PML_TURNS_BEFORE} "
              "--out runs/val_before_hold_s1 --workers 2", None, "the seed-0 quick runs stand for both seeds"),
            C(f"pml-sumo evaluate --suite validation --seed 1 --agent mp --agent pml {PML_STRAIGHT_BEFORE} "
              "--out runs/val_hold_s1 --workers 2", None, "the seed-0 quick runs stand for both seeds"))),
    Target("validation-straight-through", "the default pml holding its heading across a 'straight' junction, "
           "on the validation suite, two seeds",
           ("docs/generalisation.md#the-default-pml-straight-across-a-junction-on-the-validation-suite",),
           (C(f"pml-sumo evaluate --suite validation --agent mp --agent pml {PML_KERB_BEFORE} "
              "--out runs/val_straight_through --workers 2",
              f"pml-sumo evaluate --town village --track B --agent mp --agent pml {PML_KERB_BEFORE} "
              f"--out {{out}}/val_straight {Q2}"),
            C(f"pml-sumo evaluate --suite validation --seed 1 --agent mp --agent pml {PML_KERB_BEFORE} "
              "--out runs/val_straight_through_s1 --workers 2", None, "the seed-0 quick run stands for both seeds"))),
    Target("validation-kerb-memory", "the default pml keeping its lane along the kerb it remembers, "
           "on the validation suite, two seeds, and the settings tried",
           ("docs/generalisation.md#the-default-pml-along-the-kerb-it-remembers-on-the-validation-suite",),
           (C("pml-sumo evaluate --suite validation --agent mp --agent pml --out runs/val_memory --workers 2",
              f"pml-sumo evaluate --town village --track B --agent mp --agent pml --out {{out}}/val_memory {Q2}"),
            C("pml-sumo evaluate --suite validation --seed 1 --agent mp --agent pml "
              "--out runs/val_memory_s1 --workers 2", None, "the seed-0 quick run stands for both seeds"),
            *(C(f"pml-sumo evaluate --suite validation --seed {seed} --agent mp --agent pml {options} "
                f"--out runs/val_memory_{name}{'_s1' if seed else ''} --workers 2", None,
                "the seed-0 quick run of the default stands for the variants")
              for name, options, seeds in (
                  ("lookahead6", "--agent-option pml:kerb_lookahead_m=6", (0,)),
                  ("4s", "--agent-option pml:kerb_memory_s=4", (0,)),
                  ("1s", "--agent-option pml:kerb_memory_s=1", (0,)),
                  ("bends_only", "--agent-option pml:kerb_lane_keeping=false", (0,)))
              for seed in seeds))),
    Target("validation-kerb", "the default pml along the kerb it sees through turns and sharp bends, "
           "on the validation suite, two seeds",
           ("docs/generalisation.md#the-default-pml-along-the-kerb-on-the-validation-suite",),
           (C(f"pml-sumo evaluate --suite validation --agent mp --agent pml {PML_MEMORY_BEFORE} --out runs/val_kerb "
              "--workers 2",
              f"pml-sumo evaluate --town village --track B --agent mp --agent pml {PML_MEMORY_BEFORE} "
              f"--out {{out}}/val_kerb {Q2}"),
            C(f"pml-sumo evaluate --suite validation --seed 1 --agent mp --agent pml {PML_MEMORY_BEFORE} "
              "--out runs/val_kerb_s1 --workers 2", None, "the seed-0 quick run stands for both seeds"))),
    Target("validation-lane-centre", "the default pml's lane centre (where the edge was seen, or the lane's centre)",
           ("docs/generalisation.md#the-default-pmls-lane-centre-on-the-validation-suite",),
           (C("pml-sumo evaluate --suite validation --agent mp --agent pml --agent-option "
              "pml:camera_lane_centre=where_seen --out runs/val_where_seen --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --agent-option "
              f"pml:camera_lane_centre=where_seen --out {{out}}/val_where_seen {Q2}"),
            C("pml-sumo evaluate --suite validation --agent mp --agent pml --out runs/val_lane_centre --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --out {{out}}/val_lane_centre {Q2}"))),
    Target("validation-models", "the default pml on the validation suite with forward-small and forward",
           ("docs/generalisation.md#the-default-pmls-distilled-model-on-the-validation-suite",),
           (C("pml-sumo evaluate --suite validation --agent mp --agent pml --agent-option pml:search=all "
              "--out runs/val_small_e3 --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --agent-option pml:search=all "
              f"--out {{out}}/val_small {Q2}"),
            C("pml-sumo evaluate --suite validation --agent mp --agent pml --agent-option pml:search=all "
              "--agent-option pml:model_dir=forward --out runs/val_full_now --workers 2",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --agent-option pml:search=all "
              f"--agent-option pml:model_dir=forward --out {{out}}/val_full {Q2}"))),
    Target("validation-search", "the default pml's candidate search (window 6, window 4) on the validation suite",
           ("docs/generalisation.md#the-default-pmls-candidate-search-on-the-validation-suite",),
           (C("pml-sumo evaluate --suite validation --agent mp --agent pml --agent-option pml:search=window "
              "--agent-option pml:search_window=6 --out runs/val_window6 --workers 1",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --agent-option pml:search=window "
              f"--agent-option pml:search_window=6 --out {{out}}/val_window6 {Q2}"),
            C("pml-sumo evaluate --suite validation --agent mp --agent pml --agent-option pml:search=window "
              "--agent-option pml:search_window=4 --out runs/val_window --workers 1",
              f"pml-sumo evaluate --town village --track A --agent mp --agent pml --agent-option pml:search=window "
              f"--agent-option pml:search_window=4 --out {{out}}/val_window {Q2}"))),
    # ---- docs/models.md
    Target("forward-validation", "the shipped forward models' identifiability on the validation suite's networks",
           ("docs/models.md#the-default-pmls-model-forward-small-distilled-from-forward",),
           (*(C(f"pml-sumo make-networks --family {f} --count {n} --seed 0 --out nets/valsuite",
                QNETS if f == "grid" else None, "" if f == "grid" else "one quick network serves every family")
              for f, n in (("grid", 2), ("spider", 1), ("random", 2), ("ramps", 2))),
            C("pml-sumo collect --town-set nets/valsuite --pairs 2800 --seed 11 --out corpus/valsuite_pairs_64",
              f"pml-sumo collect --town-set {{out}}/nets {QCOLLECT} --seed 11 --out {{out}}/valsuite_pairs"),
            C("pml-sumo eval-forward --model forward --model forward-small --data corpus/valsuite_pairs_64 "
              "--max-pairs 400 --no-ceiling",
              "pml-sumo eval-forward --model forward --model forward-small --data {out}/valsuite_pairs "
              "--max-pairs 40 --no-ceiling --grid {out}/valsuite_grid.png"),
            C("pml-sumo collect --town-set nets/valsuite --pairs 11200 --seed 12 --out corpus/valsuite_pairs_64_s12",
              f"pml-sumo collect --town-set {{out}}/nets {QCOLLECT} --seed 12 --out {{out}}/valsuite_pairs_s12"),
            C("pml-sumo eval-forward --model forward --model forward-small --data corpus/valsuite_pairs_64_s12 "
              "--max-pairs 1600 --no-ceiling",
              "pml-sumo eval-forward --model forward --model forward-small --data {out}/valsuite_pairs_s12 "
              "--max-pairs 40 --no-ceiling --grid {out}/valsuite_grid_s12.png"))),
    Target("forward-distill-candidates", "forward-small trained further on the teacher's futures at more steering "
           "values (validation identifiability and driving; not adopted)",
           ("docs/models.md#distilling-the-teachers-response-to-steering-not-adopted",),
           (*make_networks(1, "nets/train12", ("grid", "spider", "random"), count=12),
            *make_networks(1, "nets/train12", ("ramps",), count=6, quick=False),
            *make_networks(2, "nets/val", ("grid", "spider", "random", "ramps"), quick=False),
            C("pml-sumo collect --town highway --town-set nets/train12 --val-town-set nets/val --town-weight highway=4 "
              "--pairs 80000 --out corpus/pairs_64_div --workers 2",
              f"pml-sumo collect --town-set {{out}}/nets {QCOLLECT} --out {{out}}/distill_pairs"),
            C("pml-sumo train-forward --data corpus/pairs_64_div --out corpus/fwd_small_k4 --up-filters 128,64,32,16 "
              "--init-from forward-small --distill-from forward --distill-candidates 4 --epochs 2 --lr 3e-4 "
              "--lr-schedule cosine --threads 2",
              "pml-sumo train-forward --data {out}/distill_pairs --out {out}/fwd_small_k4 --up-filters 128,64,32,16 "
              "--init-from forward-small --distill-from forward --distill-candidates 4 --epochs 1 --lr 3e-4 "
              "--threads 1"),
            C("pml-sumo train-forward --data corpus/pairs_64_div --out corpus/fwd_small_k6n --up-filters 128,64,32,16 "
              "--init-from corpus/fwd_small_k4/best --distill-from forward --distill-weight 0.6 "
              "--distill-candidates 6 --distill-near 0.5 --epochs 2 --lr 2e-4 --lr-schedule cosine --threads 2",
              "pml-sumo train-forward --data {out}/distill_pairs --out {out}/fwd_small_k6n --up-filters 128,64,32,16 "
              "--init-from {out}/fwd_small_k4/best --distill-from forward --distill-weight 0.6 "
              "--distill-candidates 6 --distill-near 0.5 --epochs 1 --lr 2e-4 --threads 1"),
            C("pml-sumo eval-forward --model forward --model forward-small --model corpus/fwd_small_k4/best "
              "--model corpus/fwd_small_k6n/best --data corpus/valsuite_pairs_64_s12 --max-pairs 1600 --no-ceiling",
              "pml-sumo eval-forward --model forward-small --model {out}/fwd_small_k6n/best --data {out}/distill_pairs "
              "--max-pairs 20 --no-ceiling --grid {out}/distill_grid.png"),
            *(C(f"pml-sumo evaluate --suite validation --seed {seed} --agent mp --agent pml "
                f"--agent-option pml:model_dir=corpus/fwd_small_{m}/best --out runs/val_{m}_s{seed} --workers 2",
                f"pml-sumo evaluate --town village --track A --agent mp --agent pml "
                f"--agent-option pml:model_dir={{out}}/fwd_small_{m}/best --out {{out}}/val_{m} {Q2}"
                if seed == 0 else None, "" if seed == 0 else "the seed-0 quick run stands for both seeds")
              for m in ("k4", "k6n") for seed in (0, 1)))),
    Target("forward-test5", "both shipped families' forward models on the seed-5 test networks",
           ("docs/models.md#the-shipped-forward-model-forward-more-networks-a-cosine-schedule",),
           (*make_networks(5, "nets/test5"),
            C("pml-sumo collect --town-set nets/test5 --pairs 3200 --out corpus/test5_pairs_64",
              f"pml-sumo collect --town-set {{out}}/nets {QCOLLECT} --out {{out}}/test5_pairs"),
            C("pml-sumo eval-forward --model forward --model forward-highway --data corpus/test5_pairs_64 --max-pairs 400",
              "pml-sumo eval-forward --model forward --model forward-highway --data {out}/test5_pairs --max-pairs 40 "
              "--no-ceiling --grid {out}/test5_grid.png"))),
    Target("forward-test", "both shipped families' forward models on the seed-3 networks and the unseen built-in towns",
           ("docs/models.md#the-shipped-forward-model-forward-more-networks-a-cosine-schedule",),
           (*make_networks(3, "nets/test", ("grid", "spider", "random")),
            C("pml-sumo collect --town mountain --town bridges --town village --town-set nets/test --pairs 7200 "
              "--out corpus/test_pairs_64",
              f"pml-sumo collect --town village --town-set {{out}}/nets {QCOLLECT} --out {{out}}/test_pairs"),
            C("pml-sumo eval-forward --model forward --model forward-highway --data corpus/test_pairs_64 --max-pairs 400",
              "pml-sumo eval-forward --model forward --model forward-highway --data {out}/test_pairs --max-pairs 40 "
              "--no-ceiling --grid {out}/test_grid.png"))),
    Target("forward-towns", "the highway-only forward model on held-out highway places and the unseen towns",
           ("docs/models.md#the-highway-only-forward-model-pml-paper",),
           (C("pml-sumo collect --preset cpu --out runs/data_highway_64 --workers 2",
              f"pml-sumo collect {QCOLLECT} --out {{out}}/data_highway"),
            *(C(f"pml-sumo collect --town {t} --preset tiny --pairs 800 --shard-size 400 --out runs/data_{t}_64",
                f"pml-sumo collect --town {t} {QCOLLECT} --out {{out}}/data_{t}" if t == "village" else None,
                "" if t == "village" else "the village run stands for the three towns")
              for t in ("village", "bridges", "mountain")),
            C("pml-sumo eval-forward --model forward-highway --data runs/data_highway_64 runs/data_village_64 "
              "runs/data_bridges_64 runs/data_mountain_64",
              "pml-sumo eval-forward --model forward-highway --data {out}/data_highway {out}/data_village "
              "--max-pairs 40 --no-ceiling --grid {out}/towns_grid.png"))),
    # ---- docs/gym.md
    Target("gym-speed", "Gymnasium env steps/s beside highway-env (random and zero steering)",
           ("docs/gym.md#benchmark",),
           (C("python benchmarks/bench_gym.py --rounds 3 --policy random --sumo-share",
              "python benchmarks/bench_gym.py --steps 40 --vector-steps 4 --egos 4 --rounds 1 --sumo-share"),
            C("python benchmarks/bench_gym.py --rounds 3 --policy zero --track B",
              "python benchmarks/bench_gym.py --steps 40 --vector-steps 4 --egos 4 --rounds 1 --policy zero --track B"))),
    # ---- benchmarks/README.md
    Target("bench-decision", "one ego's decision (whole act()) and the planner's parts (benchmarks tables)",
           ("benchmarks/README.md",),
           (C("python benchmarks/bench_planner.py --agents-only --threads 1 --repeats 20 --agent pml "
              "--agent pml-fast --precision fp32",
              "python benchmarks/bench_planner.py --agents-only --threads 1 --repeats 2 --agent pml --precision fp32"),
            C("python benchmarks/bench_planner.py", None, "all models at 64 and 160 px: the row above runs the script"),
            C("python benchmarks/bench_act.py", "python benchmarks/bench_act.py --egos 2 --repeats 2"),
            C("python benchmarks/bench_planner_batch.py --egos 48", "python benchmarks/bench_planner_batch.py --egos 2 --repeats 1"),
            C("python benchmarks/bench_ssim.py", None, "takes no budget options and runs about 25 s"),
            C("python benchmarks/bench_onednn_time.py", None, "oneDNN verbose timing of a whole decision; no tiny budget"))),
    Target("bench-kerb-memory", "the default pml's kerb memory at scale, on and off, two alternating runs "
           "(benchmarks/README.md)",
           ("benchmarks/README.md#avx2-machine-amd-epyc-2-cores-no-avx-512-no-bf16-the-portable-fp32-path",),
           tuple(C(f"python benchmarks/bench_eval.py --agent pml --egos 64 --backend local --town highway --profile{off}",
                   f"python benchmarks/bench_eval.py --agent pml --egos 2 --workers 1 --backend local --town village "
                   f"--profile{off}" if run == 1 else None, "" if run == 1 else "the first run's quick runs stand for it")
                 for run in (1, 2)
                 for off in ("", " --agent-option kerb_memory_s=0 --agent-option kerb_lane_keeping=false"))),
    Target("bench-scale", "agents at scale and the evaluation pool (ego-decisions/s; benchmarks tables)",
           ("benchmarks/README.md",),
           (C("pml-sumo evaluate --town village --track A --track B --track C --seed 0 --seed 1 --seed 2 --seed 3 "
              "--agent pml --agent-option pml:precision=fp32 --max-egos 24 --workers 2 --profile --no-progress "
              "--out runs/cmp_scale",
              f"pml-sumo evaluate --town village --track A --agent pml --agent-option pml:precision=fp32 --profile "
              f"--out {{out}}/cmp_scale {Q}"),
            C("python benchmarks/bench_eval.py --agent pml --egos 128 --backend local --town highway --profile",
              "python benchmarks/bench_eval.py --agent pml --egos 2 --workers 1 --backend local --town village --profile"),
            C("python benchmarks/bench_eval.py --egos 256 --backend both",
              None, "the local pool is covered by the row above; Ray start-up alone is too long for --quick"),
            C("python benchmarks/bench_ray_cluster.py --towns village bridges --tracks A B C --lanes 0 1 "
              "--seeds 0 1 2 3 --egos 8",
              None, "starts a two-node Ray cluster: too long for --quick"),
            C("python benchmarks/bench_collect.py", "python benchmarks/bench_collect.py --pairs 200 --workers 1"),
            C("python benchmarks/bench_renderer.py", "python benchmarks/bench_renderer.py --quick --towns village "
              "--sizes 64 --city-km 0"),
            C("python benchmarks/bench_bridge.py --town village --track C --spacing-m 8",
              "python benchmarks/bench_bridge.py --town village --track C --spacing-m 8 --egos 4 --steps 20 --repeat 1"))),
    Target("bench-training", "collection and training times (benchmarks' other timings)",
           ("benchmarks/README.md#other-timings",),
           (C("./run.sh demo", None, "about 80 s even on one track; tests/agents/test_demo_smoke.py runs the demo"),
            C("pml-sumo collect --preset cpu --out runs/data_highway_64 --workers 2",
              f"pml-sumo collect {QCOLLECT} --out {{out}}/data_highway"),
            C("pml-sumo train-forward --data runs/data_highway_64 --out runs/fwd_scratch --epochs 6 --lr 1e-3",
              "pml-sumo train-forward --data {out}/data_highway --out {out}/fwd_scratch --epochs 1 --lr 1e-3"),
            C("pml-sumo collect-demos --preset cpu --out runs/bc_demos_highway_64",
              "pml-sumo collect-demos --preset tiny --demos 80 --recovery 40 --shard-size 60 --out {out}/bc_demos"),
            C("pml-sumo train-bc --data runs/bc_demos_highway_64 --out runs/bc_cpu --threads 1",
              "pml-sumo train-bc --data {out}/bc_demos --out {out}/bc --epochs 1 --threads 1"))),
)
