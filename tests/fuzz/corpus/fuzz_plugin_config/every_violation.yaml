weight: .inf
count: -1
frame: wrold
leaf_sizes: []
extra: 1
