"""Specialising a small model to one ontology: generated data (data.py), LoRA (lora.py), the
training recipe (train.py). Importing this package is cheap; torch loads only to train."""
