"""Data only: plain-XML network sources, built .net.xml files and tracks files of the built-in towns."""
