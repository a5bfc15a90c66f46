say { en = "a function the API does not have" }
explode_the_scene()
