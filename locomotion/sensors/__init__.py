"""Sensors: contact/air-time bookkeeping (height scanners arrive with the terrain)."""
