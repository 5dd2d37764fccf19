# A one-robot PUMA 560 task in cm; the tests make its third joint prismatic.
units: {length: cm, angle: deg}
workcell:
  robots:
    - {name: p, model: puma560, base: identity, grasp: identity, home: [0, 0, 0, 0, 0, 0]}
  object: {shape: box, size: [10, 10, 10], mass: 1, pose: {position: [50, 0, 30]}}
phases:
  - cooperation: {vias: [{translate: [0, 0, 5], duration: 1}]}
