# Published by the learner after every training round.
uint32 round            # training rounds so far
uint32 n_samples        # training-set size
uint32 samples_trained  # samples in this round (<= m_train)
float64 loss            # mean negative objective per sample of the round (ELBO, or marginal likelihood)
float64 wall_time       # [s]
string incident         # empty, or what went wrong numerically and how it was handled
string family           # the model that serves the learner's predictions after this round: svdkl, exact_gp, or
                        # auto's member (svdkl, exact_gp/matern52, exact_gp/rbf)
string choice           # empty, or the auto family's decision of this round with each family's held-out score
