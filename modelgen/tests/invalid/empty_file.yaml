# expect: empty_file.yaml:1:1; found an empty file; start from one of the layouts
# nothing but comments
