# libFuzzer harnesses (IVRL_FUZZ, the fuzz preset): one per reader of untrusted files. Seeds in corpus/NAME.
ivrl_add_fuzzer(fuzz_scenario SOURCES scenario_fuzzer.cpp LIBS ivrl_envs)
ivrl_add_fuzzer(fuzz_config SOURCES config_fuzzer.cpp LIBS ivrl_agents)
ivrl_add_fuzzer(fuzz_csv SOURCES csv_fuzzer.cpp LIBS ivrl_core)
ivrl_add_fuzzer(fuzz_checkpoint SOURCES checkpoint_fuzzer.cpp LIBS ivrl_agents ivrl_presets)
ivrl_use_torch_pch(fuzz_checkpoint)
# LibTorch 1.13's TorchScript importer (torch::jit::ScriptTypeParser::parseClassConstant) segfaults on some
# crafted state.pt files (known_torch_crashes/); a segfault inside torch cannot be caught, so the short run in
# the test command would fail by chance. The harness stays built for long runs (tests/fuzz/README.md); the fix
# is a checkpoint format that does not go through TorchScript's source importer.
set_tests_properties(fuzz.fuzz_checkpoint PROPERTIES DISABLED TRUE)
