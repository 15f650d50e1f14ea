weight: 1
weight: 2
