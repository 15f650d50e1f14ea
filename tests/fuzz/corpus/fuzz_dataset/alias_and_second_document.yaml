candidate_0: &a
  method: {type: 1}
candidate_1: *a
---
candidate_2: {}
