"""Neural models (PyTorch): the forward transition model and the behavioural-cloning network."""
