# expect: missing_module_types.yaml:2:1; missing required key `module_types`
name: x
chain: [ { module: m, joint: A } ]
