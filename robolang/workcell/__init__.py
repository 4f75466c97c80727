"""Workcells: the arms of a station, where they stand, their tools and hands, and contact surfaces."""
