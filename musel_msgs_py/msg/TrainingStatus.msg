# Published by the learner after every training round.
uint32 round            # training rounds so far
uint32 n_samples        # training-set size
uint32 samples_trained  # samples in this round (<= m_train)
float64 loss            # mean negative ELBO per sample of the round
float64 wall_time       # [s]
string incident         # empty, or what went wrong numerically and how it was handled
