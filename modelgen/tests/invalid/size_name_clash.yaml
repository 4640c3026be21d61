# expect: size_name_clash.yaml:4:3; at `sizes.adult_tall`; duplicate size preset in CamelCase `AdultTall`, already defined at line 3
sizes:
  adult__tall: one
  adult_tall: two
name: x
module_types:
  m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
