"""Top library layer: scenario matrices, runners, metrics and reports; drives pml_sumo.

`scenario` (the matrix and its YAML config), `perturb` (mask and steering noise), `towns`
(lane-width copies), `agents` (agent + renderer wiring), `worker` (one batch = one SUMO session),
`plan` (packing episodes into sessions), `backends` / `ray_backend` (local process pool, Ray),
`runner` (resumable runs with retries), `results` (the append-only table), `metrics`, `tables`,
`plots`, `report`, and `api` (`pml_sumo.evaluate`). Nothing is imported here.
"""
