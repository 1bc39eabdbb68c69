# engine/body
