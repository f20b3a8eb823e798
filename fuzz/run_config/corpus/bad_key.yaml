explorer:
  grpah: {}
