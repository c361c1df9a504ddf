scenes: [a.yaml, b.yaml]
controllers: [active, high-compliance]
seeds: [0, 1, 18446744073709551615]
duration_s: 0.5
