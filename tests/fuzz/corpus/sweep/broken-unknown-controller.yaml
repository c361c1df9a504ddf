scenes: [a.yaml]
controllers: [passive]
