# A ',' after the top-level node had made the YAML reader loop without end, allocating memory.
# expect: text_after_document.yaml:3:14: error: YAML syntax error: text after the top-level node
{name: comma}, {time: {revolutions: 1}}
