# Placeholder: filled in by the folder's owner.
