# Test tracks of the mountain town: a closed 2+2 lane loop with elevation. loop_e runs
# counter-clockwise from S over the east side to N; -loop_e is its opposite direction.
town: mountain
tracks:
  A:
    kind: straight
    description: the east straight, both directions, both lanes
    variants:
      - {edges: [loop_e], lane: 0, start: [900, 160], end: [900, 340]}
      - {edges: [loop_e], lane: 1, start: [900, 160], end: [900, 340]}
      - {edges: [-loop_e], lane: 0, start: [900, 340], end: [900, 160]}
      - {edges: [-loop_e], lane: 1, start: [900, 340], end: [900, 160]}
  B:
    kind: one_turn
    description: round the north-east corner (R 150 m)
    variants:
      - {edges: [loop_e], lane: 0, start: [900, 160], end: [560, 500]}
      - {edges: [loop_e], lane: 1, start: [900, 160], end: [560, 500]}
      - {edges: [-loop_e], lane: 0, start: [560, 500], end: [900, 160]}
      - {edges: [-loop_e], lane: 1, start: [560, 500], end: [900, 160]}
  C:
    kind: two_turns
    description: round both east corners, climbing and descending
    variants:
      - {edges: [loop_e], lane: 0, start: [560, 0], end: [560, 500]}
      - {edges: [loop_e], lane: 1, start: [560, 0], end: [560, 500]}
      - {edges: [-loop_e], lane: 0, start: [560, 500], end: [560, 0]}
      - {edges: [-loop_e], lane: 1, start: [560, 500], end: [560, 0]}
  J:
    kind: junction
    description: leave the loop at S, turning left into the town (needs route commands)
    variants:
      - {edges: [loop_w, ramp_s], lane: 1, start: [300, 0], end: [450, 120]}
