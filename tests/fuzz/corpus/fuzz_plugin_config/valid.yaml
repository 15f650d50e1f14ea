weight: 2
count: 3
frame: object
active: true
leaf_sizes: [0.01, 0.02]
nested: {a: [{}, {b: 1}]}
