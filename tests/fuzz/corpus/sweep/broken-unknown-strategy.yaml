scenes: [a.yaml]
strategies: [spiral]
