"""Recordings of runs: the Recorder protocol, the rerun (.rrd) recorder and a reader for tests."""
