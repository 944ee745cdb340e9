# libFuzzer harnesses (IVRL_FUZZ, the fuzz preset): one per reader of untrusted files. Seeds in corpus/NAME.
ivrl_add_fuzzer(fuzz_scenario SOURCES scenario_fuzzer.cpp LIBS ivrl_envs)
ivrl_add_fuzzer(fuzz_config SOURCES config_fuzzer.cpp LIBS ivrl_agents)
ivrl_add_fuzzer(fuzz_csv SOURCES csv_fuzzer.cpp LIBS ivrl_core)
ivrl_add_fuzzer(fuzz_checkpoint SOURCES checkpoint_fuzzer.cpp LIBS ivrl_agents ivrl_presets)
ivrl_use_torch_pch(fuzz_checkpoint)
