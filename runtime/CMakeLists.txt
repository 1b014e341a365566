# kse_runtime: the statechart engine generated code links. No dependency on the generator.
