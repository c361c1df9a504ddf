# The force-regulation sweep: Exp 2's protocol on everyday cups and mugs of
# 0.08-0.12 m inside (data/objects/cup-080 ... cup-120, mug-100 with a
# handle), narrower than the shipped cups, with every controller and three seeds.
#   palpate sweep data/sweeps/everyday-cups.yaml --out runs/everyday-cups --jobs 2 --score
scenes:
  - ../scenes/exp2-cup-080.yaml
  - ../scenes/exp2-cup-090.yaml
  - ../scenes/exp2-mug-100.yaml
  - ../scenes/exp2-cup-110.yaml
  - ../scenes/exp2-cup-120.yaml
controllers: [active, low-compliance, high-compliance]
seeds: [1, 2, 3]
