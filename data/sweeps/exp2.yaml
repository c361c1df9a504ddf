# Exp 2 of the thesis (Table 4.3): the four cups, each with the active
# controller and the two compliant baselines of Table 4.2.
#   palpate sweep data/sweeps/exp2.yaml --out runs/exp2 --jobs 2
scenes:
  - ../scenes/exp2-cup1.yaml
  - ../scenes/exp2-cup2.yaml
  - ../scenes/exp2-cup3.yaml
  - ../scenes/exp2-cup4.yaml
controllers: [active, low-compliance, high-compliance]
seeds: [1]
