# (populated by a later stage)
