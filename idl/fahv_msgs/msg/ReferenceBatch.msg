# Consecutive /fahv/reference samples, in step order, for the recorder:
# published by reference_node on /fahv/_batch/reference, one message per 64
# steps (fewer in the last), so that recording costs one send per batch.
uint32 count                   # [-] samples[0 .. count-1] are valid
Reference[64] samples          # [-] the samples, as published on /fahv/reference
