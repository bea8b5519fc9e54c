"""LaTeX and Markdown for the book."""
