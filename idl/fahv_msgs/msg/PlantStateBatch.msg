# Consecutive /fahv/plant/state samples, in step order, for the recorder:
# published by plant_node on /fahv/_batch/plant/state, one message per 64 steps
# (fewer in the last), so that recording costs the loop one send per batch.
uint32 count                   # [-] samples[0 .. count-1] are valid
PlantState[64] samples         # [-] the samples, as published on /fahv/plant/state
