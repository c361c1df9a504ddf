scenes: [../scenes/exp2-cup1.yaml]
