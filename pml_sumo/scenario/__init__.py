"""What an episode runs under, shared by the evaluation (`pml_sumo.eval`) and the Gym environments
(`pml_sumo.gym`): perturbations and their presets (`perturbations`), mask and steering noise
(`perturb`), background traffic (`traffic`) and the town cache with lane-width copies and tracks
files (`town_cache`). The collision rule between egos is a session option
(`pml_sumo.sim.session.SessionConfig.ego_collisions`)."""
