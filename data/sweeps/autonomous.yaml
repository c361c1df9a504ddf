# Exploring without hand-written references (issue 17): every shipped object
# of the thesis' experiments and the everyday cups with its scene's fixed
# references, with random touches and with next-best touches in the scene's
# exploration region (the cups' scenes give the planners their plunge
# posture), each seed setting the object down anew. The fixed runs last their
# scene's duration_s (30-50 s), the planned ones the budget; --score scores
# each on its object's region (the cups' inside, the table's top, the others'
# exposed surface), and the report compares the strategies' coverage over time.
#   palpate sweep data/sweeps/autonomous.yaml --out runs/autonomous --jobs 2 --score
# 117 runs, 10,635 s simulated (9,360 s of them planned): 12-18 minutes with
# --jobs 2 and --score on a 2-core machine, longer when it is shared
# (docs/NOTES.md).
scenes:
  - ../scenes/exp1-table.yaml
  - ../scenes/exp1-spheres.yaml
  - ../scenes/exp2-cup1.yaml
  - ../scenes/exp2-cup2.yaml
  - ../scenes/exp2-cup3.yaml
  - ../scenes/exp2-cup4.yaml
  - ../scenes/exp3-vacuum-hand1.yaml
  - ../scenes/exp3-mailbox-hand1.yaml
  - ../scenes/exp2-cup-080.yaml
  - ../scenes/exp2-cup-090.yaml
  - ../scenes/exp2-mug-100.yaml
  - ../scenes/exp2-cup-110.yaml
  - ../scenes/exp2-cup-120.yaml
controllers: [active]
strategies: [fixed, random, next-best-touch]
seeds: [1, 2, 3]
budget_s: 120
