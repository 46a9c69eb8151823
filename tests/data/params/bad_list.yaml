test:
  gains: [1.0, abc]
