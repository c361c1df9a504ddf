# Exp 1's table with a noisy skin (0.5, 1 and 1.5 mm per axis on every
# contact point), 10 placements each, to score palpate bump under position
# noise against the noiseless exp1-table (docs/NOTES.md, "Bump localization
# under position noise").
#   palpate sweep data/sweeps/exp1-noise.yaml --out runs/exp1-noise --jobs 2 --score
scenes:
  - ../scenes/exp1-table-noise-0.5mm.yaml
  - ../scenes/exp1-table-noise-1mm.yaml
  - ../scenes/exp1-table-noise-1.5mm.yaml
controllers: [active]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
