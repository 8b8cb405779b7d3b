# (to be filled in)
