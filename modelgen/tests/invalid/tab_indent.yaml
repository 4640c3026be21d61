# expect: tab_indent.yaml:4:1; found character that cannot start any token; never tabs
name: x
module_types:
	m: { kind: revolute, axis: z }
chain: [ { module: m, joint: A } ]
