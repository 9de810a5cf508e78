# pml and pml-route with a forward model trained on exploration data spread over the roads:
#   pml-sumo collect --preset cpu --road-share 0.5 --steering-sampler uniform --out runs/data_highway_64_roads
#   pml-sumo train-forward --data runs/data_highway_64_roads --out runs/fwd_roads --epochs 6 --lr 1e-3 --loss bce --threads 1
towns: [highway, mountain, bridges, village]
tracks: [B, C]
lanes: all
agents: [pml, pml-route]
seeds: [0]
perturbations: [none]
agent_options:
  pml: {model_dir: runs/fwd_roads/best}
  pml-route: {model_dir: runs/fwd_roads/best}
