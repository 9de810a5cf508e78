"""Datasets: exploration pairs and demonstrations, written as shards with a pandas manifest."""
