# Test tracks of the village town (unseen test town): two-lane streets (3.5 m lanes).
# Edge `south` runs from junction Tw down, along the south street and up to Te; `north` likewise.
town: village
tracks:
  A:
    kind: straight
    description: south and north streets, both directions
    variants:
      - {edges: [south], lane: 0, start: [30, 0], end: [230, 0]}
      - {edges: [-south], lane: 0, start: [230, 0], end: [30, 0]}
      - {edges: [north], lane: 0, start: [40, 172], end: [220, 144]}
      - {edges: [-north], lane: 0, start: [220, 144], end: [40, 172]}
  B:
    kind: one_turn
    description: round the south-west and the north-east corners
    variants:
      - {edges: [south], lane: 0, start: [0, 70], end: [120, 0]}
      - {edges: [-south], lane: 0, start: [120, 0], end: [0, 70]}
      - {edges: [north], lane: 0, start: [150, 157], end: [260, 105]}
      - {edges: [-north], lane: 0, start: [260, 105], end: [150, 157]}
  C:
    kind: two_turns
    description: round both corners of the south street and of the north street
    variants:
      - {edges: [south], lane: 0, start: [0, 70], end: [260, 60]}
      - {edges: [-south], lane: 0, start: [260, 60], end: [0, 70]}
      - {edges: [north], lane: 0, start: [0, 110], end: [260, 100]}
      - {edges: [-north], lane: 0, start: [260, 100], end: [0, 110]}
  J:
    kind: junction
    description: turn into the middle street at Tw (needs route commands)
    variants:
      - {edges: [-south, mid], lane: 0, start: [0, 30], end: [100, 88]}
      - {edges: [-north, mid], lane: 0, start: [0, 150], end: [100, 88]}
