"""The effect model (wing musel_ros.model): three families behind one interface (family.py, families.py; docs/MODEL.md):
the paper's SVDKL (below), an exact GP per effect (exact_gp.py, stationary.py) and `auto`, which trains both and
serves the one with the lowest held-out error (auto.py). The rest of this docstring is the SVDKL's: an MLP feature
extractor under one sparse variational GP per effect output.

Paper Sec. 3.2 (SVDKL backbone) and Sec. 4.1 (its settings): x = (sin a, cos a, pos_x, pos_y) goes through an MLP
4-32-64-32 (ReLU after all but the last layer) to a feature z; one SVGP per effect output (dx, dy) with M=20 learned
inducing points in feature space and an RBF kernel; a Gaussian likelihood with one noise per output; the minibatch
ELBO maximised with Adam (lr 5e-3). Sec. 3.3 takes the total predictive std as the uncertainty sigma(x), so `predict`
returns the std of y (latent variance plus likelihood noise), aggregated over the outputs as sqrt(sum of variances).
Sec. 4.1's prioritized training: every round trains one epoch over the m_train least-trained samples.

Why the ELBO and its gradient are written out here: at the paper's sizes one optimizer step is a few hundred tiny
tensor operations, and gpytorch's generic machinery (lazy kernel tensors, linear operators, distributions, autograd
over all of it) costs ~13 ms a step on one CPU thread, where a whole round over 2000 samples has 50 ms. The parameters
still live in gpytorch modules (ApproximateGP with an IndependentMultitaskVariationalStrategy over a whitened
VariationalStrategy, ScaleKernel(RBFKernel), ConstantMean, MultitaskGaussianLikelihood), and `FusedObjective`
computes the same whitened-SVGP ELBO from them, with the gradient derived by hand (no autograd graph, ~160 tensor
operations a step), and all parameters are views into one flat tensor so that Adam (`FlatAdam`) is one update of one
tensor. gpytorch's own computation stays available as `ModelConfig(elbo="gpytorch")`: the tests check that both give
the same loss, gradients and predictions, and scripts/bench/bench_learner.py compares their speed and test RMSE (on a
2-core machine, one thread: a round over 2000 samples ~42 ms fused against ~380 ms through gpytorch, same RMSE).

Each effect is divided by its scale inside the model (musel_ros.model.scales: declared by the task, else measured
on the test grid), so that the GP's unit-scale priors and initial hyperparameters fit effects of any unit and size;
every number that leaves the model is in the effects' own units (the push tasks: metres).

Modules: config (ModelConfig: every family's settings, no torch), scales (each effect's scale, no torch), family (the
interface, the training set), families (names, building, loading, lockstep groups), checkpoints (the file format);
the SVDKL's gp (the gpytorch modules), elbo (the fused and the gpytorch objective), elementwise, optim (FlatAdam),
group (ModelGroup), effect_model (EffectModel: prioritized training, prediction); exact_gp and stationary; auto.
"""
