scenes:
  - ../scenes/exp2-cup-080.yaml
  - ../scenes/exp2-cup-090.yaml
  - ../scenes/exp2-mug-100.yaml
  - ../scenes/exp2-cup-110.yaml
  - ../scenes/exp2-cup-120.yaml
controllers: [active, low-compliance, high-compliance]
seeds: [1, 2, 3]
