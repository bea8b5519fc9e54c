"""Figures as byte-stable SVG."""
