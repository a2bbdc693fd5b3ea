# The asset generator.
