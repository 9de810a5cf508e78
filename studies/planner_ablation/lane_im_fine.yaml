# pml with imagined lane preferences and the fine candidate set
towns: [highway, mountain, bridges, village]
tracks: [B, C]
lanes: all
agents: [pml]
seeds: [0]
perturbations: [none]
agent_options:
  pml: {imagined_preference: true, candidates: fine}
