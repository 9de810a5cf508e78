"""What an ego sees: ego-view cameras over a town, road scenes, preference views."""
