format: jb-book
root: book/intro
parts:
  - caption: The book
    chapters:
      - file: book/references
