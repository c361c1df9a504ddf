# Exp 1 of the thesis (Figure 4.10): the table with the bump and the shape of
# spheres, each explored 10 times by the active controller; each seed sets
# the object down anew (the scenes' object.placement_noise).
#   palpate sweep data/sweeps/exp1.yaml --out runs/exp1 --jobs 2
scenes:
  - ../scenes/exp1-table.yaml
  - ../scenes/exp1-spheres.yaml
controllers: [active]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
