scenes:
  - ../scenes/exp2-cup1.yaml
  - ../scenes/exp2-cup2.yaml
  - ../scenes/exp2-cup3.yaml
  - ../scenes/exp2-cup4.yaml
controllers: [active, low-compliance, high-compliance]
seeds: [1]
