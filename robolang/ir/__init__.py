"""The dialect-neutral intermediate representation that both front ends produce and the executor runs."""
