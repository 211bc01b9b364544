# Push: the task class and its plugin module (siglab_add_ode_task, plugins/envs/odekit).
siglab_add_ode_task(push)
