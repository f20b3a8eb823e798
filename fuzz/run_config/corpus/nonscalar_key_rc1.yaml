explorer:
  [a, b]: 1
