scenes: [a.yaml, b.yaml]
controllers: [active, high-compliance]
strategies: [fixed, random]
seeds: [0, 1, 18446744073709551615]
duration_s: 0.5
budget_s: 120
