source: x
groups:
  g: {model: no_such_model}
