# expect-contains: : YAML syntax error:
terrain: {min: [-10, -10], max: [10, 10]
course: {start: [-5, 0], goal: [5, 0]}
