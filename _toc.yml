# Table of contents (sphinx-external-toc, jb-book format).
# Paths are relative to the repository root and given without suffix.
format: jb-book
root: book/intro
chapters:
  - file: book/inversion
  - file: book/polynomials
  - file: book/ideal
  - file: book/example1
  - file: book/example2
  - file: book/errata
  - file: book/beyond
  - file: book/singularities
  - file: book/atlas
  - file: book/explorer
  - file: book/concordance
  - file: book/reproducibility
  - file: book/api
