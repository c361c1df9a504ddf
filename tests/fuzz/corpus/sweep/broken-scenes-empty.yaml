scenes: []
seeds: [-1]
