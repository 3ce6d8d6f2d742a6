"""The plugin's desktop-only parts (message bar, dialogs); nothing here runs under qgis_process."""
