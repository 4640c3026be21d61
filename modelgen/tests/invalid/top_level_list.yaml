# expect: top_level_list.yaml:2:1; expected a layout: a mapping with `name`, `module_types`, `chain` and optional keys, found a list
- name: x
- chain: []
