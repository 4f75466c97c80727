"""Sweeps: many runs of one program (or many) over cell and program variations, run by Dask."""
