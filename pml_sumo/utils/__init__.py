"""Small shared utilities: plane geometry, SSIM, provenance."""
