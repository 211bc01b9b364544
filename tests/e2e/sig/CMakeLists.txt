# End-to-end: siglab runs SAC + SIG on Navigation; the database is read back with SQL.
siglab_add_test(e2e_sig_test SOURCES sig_run_test.cpp LABELS e2e TIMEOUT 600)
add_dependencies(e2e_sig_test siglab siglab_sig siglab_navigation siglab_sac)
