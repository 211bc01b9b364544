# See DESIGN; nn core lands here (siglab_nn).
