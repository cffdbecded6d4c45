"""The proof obligations of the paper: a catalogue of named conditions, their
encoders (SMT and explicit), and their verdicts."""
