# expect: syntax_error.yaml:5:1; hint: check the YAML syntax
name: x
chain: [ { module: m, joint: A }

