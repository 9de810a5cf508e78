# pml with imagined lane preferences (the paper's straight-road view per lane, as the model predicts it)
towns: [highway, mountain, bridges, village]
tracks: [B, C]
lanes: all
agents: [pml]
seeds: [0]
perturbations: [none]
agent_options:
  pml: {imagined_preference: true}
