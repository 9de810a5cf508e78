# Test tracks of the bridges town: two-lane streets (4.0 m lanes), a river at y = 150 m crossed
# by three bridges. Edge `west` runs from junction Tb round the west side to Tt; `-west` back.
town: bridges
tracks:
  A:
    kind: straight
    description: middle and west streets across the river, both directions
    variants:
      - {edges: [mid], lane: 0, start: [200, 15], end: [200, 285]}
      - {edges: [-mid], lane: 0, start: [200, 285], end: [200, 15]}
      - {edges: [west], lane: 0, start: [0, 40], end: [0, 260]}
      - {edges: [-west], lane: 0, start: [0, 260], end: [0, 40]}
  B:
    kind: one_turn
    description: round the north-west and the south-east corners
    variants:
      - {edges: [west], lane: 0, start: [0, 170], end: [150, 300]}
      - {edges: [-west], lane: 0, start: [150, 300], end: [0, 170]}
      - {edges: [east], lane: 0, start: [250, 0], end: [400, 120]}
      - {edges: [-east], lane: 0, start: [400, 120], end: [250, 0]}
  C:
    kind: two_turns
    description: round two corners and over a bridge, west and east sides
    variants:
      - {edges: [west], lane: 0, start: [150, 0], end: [150, 300]}
      - {edges: [-west], lane: 0, start: [150, 300], end: [150, 0]}
      - {edges: [east], lane: 0, start: [250, 0], end: [250, 300]}
      - {edges: [-east], lane: 0, start: [250, 300], end: [250, 0]}
  J:
    kind: junction
    description: turn into the middle street at the T-junction Tb (needs route commands)
    variants:
      - {edges: [-west, mid], lane: 0, start: [100, 0], end: [200, 100]}
      - {edges: [-east, mid], lane: 0, start: [300, 0], end: [200, 100]}
