# pml with imagined lane preferences, the fine candidate set and SSIM on the bottom 55 % of the image
towns: [highway, mountain, bridges, village]
tracks: [B, C]
lanes: all
agents: [pml]
seeds: [0]
perturbations: [none]
agent_options:
  pml: {imagined_preference: true, candidates: fine, crop_top_frac: 0.45}
