"""Training and offline evaluation of the models, from datasets the project collects."""
