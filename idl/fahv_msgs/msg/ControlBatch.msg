# Consecutive /fahv/control samples, in step order, for the recorder: published
# by controller_node on /fahv/_batch/control, one message per 64 steps (fewer
# in the last), so that recording costs the loop one send per batch.
uint32 count                   # [-] samples[0 .. count-1] are valid
Control[64] samples            # [-] the samples, as published on /fahv/control
